// codi_tile.v: the cells of Words consecutive 64-cell words of the machine (codi_machine.v),
// with their registers and the whole cell rule: what they send, what they receive, their next
// state. The machine is one tile or a row of tiles (codi_machine's TileWords); a tile sees the
// rest of the array only through the words the other tiles send (the halo inputs), so one
// word's logic is one module that synthesis tools build once and a gate-level netlist keeps as
// such.
//
// State layout. Each field of the cell state is a bit plane, bit j of word w being cell
// 64*w + j of the tile (cell index i = x + X*(y + Y*z) in the machine, spec section 1). The
// rule is written once, as bitwise logic over the 64 cells of a word, so it synthesizes to one
// copy of the cell logic per cell, and a simulator steps 64 cells with a few word operations.
// The neighbour of every cell in direction d is the cell at a fixed index offset (+-1, +-X,
// +-X*Y), so the planes a cell's neighbours send are read as the sending plane shifted by that
// offset; masks cut the +-x and +-y links that would wrap to the next row or slice, and the
// words beyond both ends of the array are zero (the machine feeds zeros into the halo there),
// standing for the BLANK cells outside the grid.
//
// Directions d: 0 +x, 1 -x, 2 +y, 3 -y, 4 +z, 5 -z. txa<d> / txd<d> is what each cell sends
// toward d on channel a / d; the cell receives from direction d its neighbour's tx toward d ^ 1.
// Channel a carries axon growth signals in OP_GROW and the neural signal in OP_SIGNAL; channel
// d carries dendrite growth signals in OP_GROW. The twelve sent planes are numbered p = 0..5
// for txa0..txa5 and 6..11 for txd0..txd5 on the tx and halo ports.
//
// The commands (codi_defs.vh) arrive as the machine executes them: op_i, addr_i and data_i are
// the machine's registered command. The cell registers have no reset (codi_machine.v, reset
// policy).
`resetall
`timescale 1ns / 1ps
`default_nettype none

module codi_tile #(
  // Row and slice length of the machine's grid, in cells (1..64 each).
  parameter integer X = 5,
  parameter integer Y = 5,
  // Words in this tile (1..4096).
  parameter integer Words = 2,
  // x and y of the tile's first cell (the cell 64 * first word of the machine).
  parameter integer PhaseX = 0,
  parameter integer PhaseY = 0,
  // Cells of the grid in this tile (1..64*Words): the tile's cells from this one on lie past
  // the grid's end, in the machine's last word.
  parameter integer Cells = 125,
  // 1: other tiles lie beside this one, so edge_o is driven for them; 0: the tile is the
  // whole array (its halo inputs are zero) and edge_o is 0, which a simulator then skips.
  parameter integer Shared = 1,
  // Zero words before and after the tile's words in a sent plane, at least the farthest word
  // a neighbour reaches (X*Y/64 + 2; derived, do not override).
  parameter integer Pad = X * Y / 64 + 2
) (
  input  wire                   clk_i,
  input  wire [2:0]             op_i,          // the command executing at this rising edge
  input  wire [31:0]            addr_i,        // its address
  input  wire [63:0]            data_i,        // its data
  input  wire                   gene_we_i,     // op_i is OP_GENE and addr_i is in the grid
  input  wire [31:0]            word_i,        // the machine's index of the tile's first word
  input  wire [2:0]             threshold_i,
  input  wire                   dendrite_or_i,
  input  wire [5:0]             rd_bit_i,      // the readout's bit within a word
  // Sent plane p's Pad words before the tile (word h at bits 64*(Pad*p + h): word
  // word_i - Pad + h of the machine) and after it (word word_i + Words + h); zero beyond the
  // array's ends.
  input  wire [64*12*Pad-1:0]   halo_lo_i,
  input  wire [64*12*Pad-1:0]   halo_hi_i,
  // What the cells at the tile's ends send, all its neighbours' halos need: plane p edge
  // word e at bits 64*(2*Pad*p + e), e < Pad the tile's word e, e >= Pad its word
  // Words - 2*Pad + e (zero where the tile has no such word).
  output wire [64*12*2*Pad-1:0] edge_o,
  // Some cell of the tile grew in this OP_GROW.
  output wire                   grew_o,
  // The readout's first stage: each field of cell 64*j + rd_bit_i at bit j, sampled on
  // clocks where no command executes.
  output reg  [Words-1:0]       rd1_t0_o,
  output reg  [Words-1:0]       rd1_t1_o,
  output reg  [Words-1:0]       rd1_g0_o,
  output reg  [Words-1:0]       rd1_g1_o,
  output reg  [Words-1:0]       rd1_g2_o,
  output reg  [Words-1:0]       rd1_sig_o,
  output reg  [Words-1:0]       rd1_a0_o,
  output reg  [Words-1:0]       rd1_a1_o,
  output reg  [Words-1:0]       rd1_a2_o,
  output reg  [Words-1:0]       rd1_a3_o
);
`include "codi_defs.vh"

  localparam integer NW = Words;          // words per state plane
  localparam integer XY = X * Y;          // cells per z slice
  localparam integer PAD = Pad;           // halo words on each side of a sent plane
  localparam integer NWP = NW + 2 * PAD;  // words per sent plane
  localparam integer AW = $clog2(NWP);    // width of a word index into a sent plane
  // Words allocated per state plane (NSA) and per sent plane (NTA). A synthesis tool (which
  // defines SYNTHESIS, as Yosys does) gets just the words used. A simulator gets
  // (1 << AW) + 8 words per array: an AW-bit word index then always lies inside the array,
  // which spares the model a range check on every access, and the 8 spare words keep the same
  // word of different planes out of the same cache sets. Nothing reads the spare words.
`ifdef SYNTHESIS
  localparam integer NSA = NW, NTA = NWP;
`else
  localparam integer NSA = (1 << AW) + 8, NTA = NSA;
`endif
  // The index of word i (plus offset o) of an array, in the word loops below. A simulator
  // gets an (AW+1)-bit index, which cannot leave the padded arrays (no range check); a
  // synthesis tool gets the loop variable itself, which it unrolls to a constant index. (An
  // index held in a loop variable of its own, assigned inside the loop, reaches Yosys as a
  // variable address: every array access became a decoder over all the words, and the
  // synthesis time grew with the square of the words: over 10 minutes at 6x6x6, 52 s without.)
`ifdef SYNTHESIS
`define CODI_W(i) (i)
`define CODI_WO(i, o) ((i) + (o))
`else
`define CODI_W(i) {1'b0, i[AW-1:0]}
`define CODI_WO(i, o) {1'b0, i[AW-1:0] + o}
`endif
  // Offset k = 64*q + r (0 <= r < 64) of each neighbour, as word and bit parts.
  localparam integer QX = 0, RX = 1;
  localparam integer QMX = -1, RMX = 63;
  localparam integer QY = X / 64, RY = X % 64;
  localparam integer QMY = -((X + 63) / 64), RMY = (64 - X % 64) % 64;
  localparam integer QZ = XY / 64, RZ = XY % 64;
  localparam integer QMZ = -((XY + 63) / 64), RMZ = (64 - XY % 64) % 64;
  // Word of a sent plane holding the first and second part of what word w receives from each
  // direction, as offsets from w (a sent plane starts PAD words before the state planes); and
  // the first word after the tile's words, in a sent plane.
  localparam integer OXI = PAD + QX, OMXI = PAD + QMX, OYI = PAD + QY, OMYI = PAD + QMY;
  localparam integer OZI = PAD + QZ, OMZI = PAD + QMZ, OENDI = PAD + NW;
  localparam integer OX1I = OXI + 1, OMX1I = OMXI + 1, OY1I = OYI + 1, OMY1I = OMYI + 1;
  localparam integer OZ1I = OZI + 1, OMZ1I = OMZI + 1;
  localparam [AW-1:0] OX = OXI[AW-1:0], OX1 = OX1I[AW-1:0], OMX = OMXI[AW-1:0];
  localparam [AW-1:0] OMX1 = OMX1I[AW-1:0], OY = OYI[AW-1:0], OY1 = OY1I[AW-1:0];
  localparam [AW-1:0] OMY = OMYI[AW-1:0], OMY1 = OMY1I[AW-1:0], OZ = OZI[AW-1:0];
  localparam [AW-1:0] OZ1 = OZ1I[AW-1:0], OMZ = OMZI[AW-1:0], OMZ1 = OMZ1I[AW-1:0];
  localparam [AW-1:0] OPAD = PAD[AW-1:0], OEND = OENDI[AW-1:0];

  // Cells of word w whose neighbour toward face f (0 +x, 1 -x, 2 +y, 3 -y) is in the grid;
  // for f = 4, the cells of word w that are in the grid (the machine's last word may be
  // partly used).
  function [63:0] face_mask(input integer w, input integer f);
    integer b, i, cx, cy;
    begin
      face_mask = 64'd0;
      for (b = 0; b < 64; b = b + 1) begin
        i = 64 * w + b;
        cx = (PhaseX + i) % X;
        cy = (PhaseY + (PhaseX + i) / X) % Y;
        if (i < Cells) begin
          case (f)
            0: face_mask[b] = (cx != X - 1);
            1: face_mask[b] = (cx != 0);
            2: face_mask[b] = (cy != Y - 1);
            3: face_mask[b] = (cy != 0);
            default: face_mask[b] = 1'b1;
          endcase
        end
      end
    end
  endfunction

  // The command's word relative to the tile: the word of OP_INJECT and OP_CLAMP, and the word
  // holding the cell of OP_GENE.
  wire [31:0] cmd_word = addr_i - word_i;
  wire [31:0] gene_word = {6'd0, addr_i[31:6]} - word_i;
  wire [AW:0] gene_w = gene_word[AW:0];
  wire        gene_here = gene_we_i && gene_word < NW;

  /////////////////////
  // Cell state      //
  /////////////////////
  // type t1:t0 (0 BLANK, 1 NEURON, 2 AXON, 3 DENDRITE), gate g2:g0, sig, acc a3:a0,
  // gene mask m0..m5, gene seed k1:k0, inject bit inj, clamp bit clamp.
  reg [63:0] t0_q [0:NSA-1], t1_q [0:NSA-1], g0_q [0:NSA-1], g1_q [0:NSA-1], g2_q [0:NSA-1], sig_q [0:NSA-1], a0_q [0:NSA-1], a1_q [0:NSA-1], a2_q [0:NSA-1], a3_q [0:NSA-1];
  reg [63:0] m0_q [0:NSA-1], m1_q [0:NSA-1], m2_q [0:NSA-1], m3_q [0:NSA-1], m4_q [0:NSA-1], m5_q [0:NSA-1], k0_q [0:NSA-1], k1_q [0:NSA-1], inj_q [0:NSA-1], clamp_q [0:NSA-1];
  reg [63:0] t0_d [0:NSA-1], t1_d [0:NSA-1], g0_d [0:NSA-1], g1_d [0:NSA-1], g2_d [0:NSA-1], sig_d [0:NSA-1], a0_d [0:NSA-1], a1_d [0:NSA-1], a2_d [0:NSA-1], a3_d [0:NSA-1];
  reg [63:0] inj_d [0:NSA-1], clamp_d [0:NSA-1];
  wire [63:0] mask_px [0:NSA-1];
  wire [63:0] mask_mx [0:NSA-1];
  wire [63:0] mask_py [0:NSA-1];
  wire [63:0] mask_my [0:NSA-1];
  wire [63:0] mask_in [0:NSA-1];

  // The gene memory: one cell written per OP_GENE. It has no reset: the host writes every
  // cell's gene before OP_LOAD reads them.
  wire [63:0] gene_lane = 64'd1 << addr_i[5:0];
  always @(posedge clk_i) begin
    if (gene_here) begin
      m0_q[gene_w] <= (m0_q[gene_w] & ~gene_lane) | (gene_lane & {64{data_i[0]}});
      m1_q[gene_w] <= (m1_q[gene_w] & ~gene_lane) | (gene_lane & {64{data_i[1]}});
      m2_q[gene_w] <= (m2_q[gene_w] & ~gene_lane) | (gene_lane & {64{data_i[2]}});
      m3_q[gene_w] <= (m3_q[gene_w] & ~gene_lane) | (gene_lane & {64{data_i[3]}});
      m4_q[gene_w] <= (m4_q[gene_w] & ~gene_lane) | (gene_lane & {64{data_i[4]}});
      m5_q[gene_w] <= (m5_q[gene_w] & ~gene_lane) | (gene_lane & {64{data_i[5]}});
      k0_q[gene_w] <= (k0_q[gene_w] & ~gene_lane) | (gene_lane & {64{data_i[6]}});
      k1_q[gene_w] <= (k1_q[gene_w] & ~gene_lane) | (gene_lane & {64{data_i[7]}});
    end
  end


  // The cell rule's decodes, written once (codi_rule.vh).
`include "codi_rule.vh"

  // One register block per word, generated in blocks of 64 words to keep each loop short.
  genvar gb, gi;
  generate
    for (gb = 0; gb < (NW + 63) / 64; gb = gb + 1) begin : g_block
      for (gi = 0; gi < 64; gi = gi + 1) begin : g_word
        if (gb * 64 + gi < NW) begin : g_used
          localparam integer W = gb * 64 + gi;
          // constants, computed once when the design is elaborated
          localparam [63:0] MaskPx = face_mask(W, 0), MaskMx = face_mask(W, 1);
          localparam [63:0] MaskPy = face_mask(W, 2), MaskMy = face_mask(W, 3);
          localparam [63:0] MaskIn = face_mask(W, 4);
          assign mask_px[W] = MaskPx;
          assign mask_mx[W] = MaskMx;
          assign mask_py[W] = MaskPy;
          assign mask_my[W] = MaskMy;
          assign mask_in[W] = MaskIn;
          // the cell registers (no reset: see the reset policy in codi_machine.v) and the
          // readout's first stage
          always @(posedge clk_i) begin
            t0_q[W] <= t0_d[W];
            t1_q[W] <= t1_d[W];
            g0_q[W] <= g0_d[W];
            g1_q[W] <= g1_d[W];
            g2_q[W] <= g2_d[W];
            sig_q[W] <= sig_d[W];
            a0_q[W] <= a0_d[W];
            a1_q[W] <= a1_d[W];
            a2_q[W] <= a2_d[W];
            a3_q[W] <= a3_d[W];
            inj_q[W] <= inj_d[W];
            clamp_q[W] <= clamp_d[W];
          end
          // the readout's first stage samples on clocks where no command executes
          always @(posedge clk_i) begin
            if (op_i == OP_NOP) begin
              rd1_t0_o[W] <= t0_q[W][rd_bit_i];
              rd1_t1_o[W] <= t1_q[W][rd_bit_i];
              rd1_g0_o[W] <= g0_q[W][rd_bit_i];
              rd1_g1_o[W] <= g1_q[W][rd_bit_i];
              rd1_g2_o[W] <= g2_q[W][rd_bit_i];
              rd1_sig_o[W] <= sig_q[W][rd_bit_i];
              rd1_a0_o[W] <= a0_q[W][rd_bit_i];
              rd1_a1_o[W] <= a1_q[W][rd_bit_i];
              rd1_a2_o[W] <= a2_q[W][rd_bit_i];
              rd1_a3_o[W] <= a3_q[W][rd_bit_i];
            end
          end
          // the inject bits: written per word, used and cleared by OP_SIGNAL; the clamp bits:
          // written per word, kept until written again; OP_LOAD clears both
          always @* begin
            inj_d[W] = inj_q[W];
            clamp_d[W] = clamp_q[W];
            case (op_i)
              OP_LOAD: begin
                inj_d[W] = 64'd0;
                clamp_d[W] = 64'd0;
              end
              OP_SIGNAL: inj_d[W] = 64'd0;
              OP_INJECT: if (cmd_word == W) inj_d[W] = data_i;
              OP_CLAMP: if (cmd_word == W) clamp_d[W] = data_i;
              default: ;
            endcase
          end
        end
      end
    end
  endgenerate

  //////////////////////////////////////
  // What each cell sends, per face   //
  //////////////////////////////////////
  // Word w of a state plane is word w + PAD of a sent plane; the PAD words before and after
  // are the halo. Each command has its own loop over the words, so that a simulation model
  // runs only the logic of the command at hand.
  reg [63:0] txa0 [0:NTA-1], txa1 [0:NTA-1], txa2 [0:NTA-1], txa3 [0:NTA-1], txa4 [0:NTA-1], txa5 [0:NTA-1];
  reg [63:0] txd0 [0:NTA-1], txd1 [0:NTA-1], txd2 [0:NTA-1], txd3 [0:NTA-1], txd4 [0:NTA-1], txd5 [0:NTA-1];
  // Loop scratch values are left out of waveforms: they hold only the last word's value.
  /* verilator tracing_off */
  reg [63:0] is_neuron, is_axon, is_dend, ax_x, ax_y, ax_z, sig_x, sig_y, sig_z;
  reg [63:0] gz_x, gz_y, gz_z;
  integer w;
  /* verilator tracing_on */
  always @* begin
    for (w = 0; w < PAD; w = w + 1) begin
      txa0[`CODI_W(w)] = halo_lo_i[64*(PAD*0+w)+:64];
      txa1[`CODI_W(w)] = halo_lo_i[64*(PAD*1+w)+:64];
      txa2[`CODI_W(w)] = halo_lo_i[64*(PAD*2+w)+:64];
      txa3[`CODI_W(w)] = halo_lo_i[64*(PAD*3+w)+:64];
      txa4[`CODI_W(w)] = halo_lo_i[64*(PAD*4+w)+:64];
      txa5[`CODI_W(w)] = halo_lo_i[64*(PAD*5+w)+:64];
      txd0[`CODI_W(w)] = halo_lo_i[64*(PAD*6+w)+:64];
      txd1[`CODI_W(w)] = halo_lo_i[64*(PAD*7+w)+:64];
      txd2[`CODI_W(w)] = halo_lo_i[64*(PAD*8+w)+:64];
      txd3[`CODI_W(w)] = halo_lo_i[64*(PAD*9+w)+:64];
      txd4[`CODI_W(w)] = halo_lo_i[64*(PAD*10+w)+:64];
      txd5[`CODI_W(w)] = halo_lo_i[64*(PAD*11+w)+:64];
      txa0[`CODI_WO(w, OEND)] = halo_hi_i[64*(PAD*0+w)+:64];
      txa1[`CODI_WO(w, OEND)] = halo_hi_i[64*(PAD*1+w)+:64];
      txa2[`CODI_WO(w, OEND)] = halo_hi_i[64*(PAD*2+w)+:64];
      txa3[`CODI_WO(w, OEND)] = halo_hi_i[64*(PAD*3+w)+:64];
      txa4[`CODI_WO(w, OEND)] = halo_hi_i[64*(PAD*4+w)+:64];
      txa5[`CODI_WO(w, OEND)] = halo_hi_i[64*(PAD*5+w)+:64];
      txd0[`CODI_WO(w, OEND)] = halo_hi_i[64*(PAD*6+w)+:64];
      txd1[`CODI_WO(w, OEND)] = halo_hi_i[64*(PAD*7+w)+:64];
      txd2[`CODI_WO(w, OEND)] = halo_hi_i[64*(PAD*8+w)+:64];
      txd3[`CODI_WO(w, OEND)] = halo_hi_i[64*(PAD*9+w)+:64];
      txd4[`CODI_WO(w, OEND)] = halo_hi_i[64*(PAD*10+w)+:64];
      txd5[`CODI_WO(w, OEND)] = halo_hi_i[64*(PAD*11+w)+:64];
    end
    case (op_i)
      OP_GROW:
        for (w = 0; w < NW; w = w + 1) begin
          is_neuron = neuron_of(t1_q[`CODI_W(w)], t0_q[`CODI_W(w)]);
          is_axon = axon_of(t1_q[`CODI_W(w)], t0_q[`CODI_W(w)]);
          is_dend = dend_of(t1_q[`CODI_W(w)], t0_q[`CODI_W(w)]);
          // a neuron's axon axis is its gate's
          ax_x = is_neuron & axis_x(g2_q[`CODI_W(w)], g1_q[`CODI_W(w)]);
          ax_y = is_neuron & g1_q[`CODI_W(w)];
          ax_z = is_neuron & g2_q[`CODI_W(w)];
          // an axon grows where its mask allows, a neuron along its axon axis; a dendrite
          // grows where its mask allows, a neuron on its four other faces
          txa0[`CODI_WO(w, OPAD)] = (is_axon & m0_q[`CODI_W(w)]) | ax_x;
          txa1[`CODI_WO(w, OPAD)] = (is_axon & m1_q[`CODI_W(w)]) | ax_x;
          txa2[`CODI_WO(w, OPAD)] = (is_axon & m2_q[`CODI_W(w)]) | ax_y;
          txa3[`CODI_WO(w, OPAD)] = (is_axon & m3_q[`CODI_W(w)]) | ax_y;
          txa4[`CODI_WO(w, OPAD)] = (is_axon & m4_q[`CODI_W(w)]) | ax_z;
          txa5[`CODI_WO(w, OPAD)] = (is_axon & m5_q[`CODI_W(w)]) | ax_z;
          txd0[`CODI_WO(w, OPAD)] = (is_dend & m0_q[`CODI_W(w)]) | (is_neuron & ~ax_x);
          txd1[`CODI_WO(w, OPAD)] = (is_dend & m1_q[`CODI_W(w)]) | (is_neuron & ~ax_x);
          txd2[`CODI_WO(w, OPAD)] = (is_dend & m2_q[`CODI_W(w)]) | (is_neuron & ~ax_y);
          txd3[`CODI_WO(w, OPAD)] = (is_dend & m3_q[`CODI_W(w)]) | (is_neuron & ~ax_y);
          txd4[`CODI_WO(w, OPAD)] = (is_dend & m4_q[`CODI_W(w)]) | (is_neuron & ~ax_z);
          txd5[`CODI_WO(w, OPAD)] = (is_dend & m5_q[`CODI_W(w)]) | (is_neuron & ~ax_z);
        end
      OP_SIGNAL:
        for (w = 0; w < NW; w = w + 1) begin
          // an axon sends to all its neighbours, a dendrite to its parent (gate), a neuron
          // along its axon axis
          is_neuron = neuron_of(t1_q[`CODI_W(w)], t0_q[`CODI_W(w)]);
          is_axon = axon_of(t1_q[`CODI_W(w)], t0_q[`CODI_W(w)]);
          is_dend = dend_of(t1_q[`CODI_W(w)], t0_q[`CODI_W(w)]);
          sig_x = sig_q[`CODI_W(w)] &
                  (is_axon | (is_neuron & axis_x(g2_q[`CODI_W(w)], g1_q[`CODI_W(w)])));
          sig_y = sig_q[`CODI_W(w)] & (is_axon | (is_neuron & g1_q[`CODI_W(w)]));
          sig_z = sig_q[`CODI_W(w)] & (is_axon | (is_neuron & g2_q[`CODI_W(w)]));
          // a dendrite sending to its parent, by the axis of its gate
          gz_x = sig_q[`CODI_W(w)] & is_dend & axis_x(g2_q[`CODI_W(w)], g1_q[`CODI_W(w)]);
          gz_y = sig_q[`CODI_W(w)] & is_dend & ~g2_q[`CODI_W(w)] & g1_q[`CODI_W(w)];
          gz_z = sig_q[`CODI_W(w)] & is_dend & g2_q[`CODI_W(w)] & ~g1_q[`CODI_W(w)];
          txa0[`CODI_WO(w, OPAD)] = sig_x | (gz_x & ~g0_q[`CODI_W(w)]);
          txa1[`CODI_WO(w, OPAD)] = sig_x | (gz_x & g0_q[`CODI_W(w)]);
          txa2[`CODI_WO(w, OPAD)] = sig_y | (gz_y & ~g0_q[`CODI_W(w)]);
          txa3[`CODI_WO(w, OPAD)] = sig_y | (gz_y & g0_q[`CODI_W(w)]);
          txa4[`CODI_WO(w, OPAD)] = sig_z | (gz_z & ~g0_q[`CODI_W(w)]);
          txa5[`CODI_WO(w, OPAD)] = sig_z | (gz_z & g0_q[`CODI_W(w)]);
          txd0[`CODI_WO(w, OPAD)] = 64'd0;
          txd1[`CODI_WO(w, OPAD)] = 64'd0;
          txd2[`CODI_WO(w, OPAD)] = 64'd0;
          txd3[`CODI_WO(w, OPAD)] = 64'd0;
          txd4[`CODI_WO(w, OPAD)] = 64'd0;
          txd5[`CODI_WO(w, OPAD)] = 64'd0;
        end
      default:
        for (w = 0; w < NW; w = w + 1) begin
          txa0[`CODI_WO(w, OPAD)] = 64'd0;
          txa1[`CODI_WO(w, OPAD)] = 64'd0;
          txa2[`CODI_WO(w, OPAD)] = 64'd0;
          txa3[`CODI_WO(w, OPAD)] = 64'd0;
          txa4[`CODI_WO(w, OPAD)] = 64'd0;
          txa5[`CODI_WO(w, OPAD)] = 64'd0;
          txd0[`CODI_WO(w, OPAD)] = 64'd0;
          txd1[`CODI_WO(w, OPAD)] = 64'd0;
          txd2[`CODI_WO(w, OPAD)] = 64'd0;
          txd3[`CODI_WO(w, OPAD)] = 64'd0;
          txd4[`CODI_WO(w, OPAD)] = 64'd0;
          txd5[`CODI_WO(w, OPAD)] = 64'd0;
        end
    endcase
  end

  //////////////////////////////////////
  // What each cell receives          //
  //////////////////////////////////////
  // rxa<d> / rxd<d>: what each cell receives from direction d on channel a / d, the one place
  // where the neighbour offsets appear. Growth uses both channels, signaling channel a.
  reg [63:0] rxa0 [0:NSA-1], rxa1 [0:NSA-1], rxa2 [0:NSA-1], rxa3 [0:NSA-1], rxa4 [0:NSA-1], rxa5 [0:NSA-1];
  reg [63:0] rxd0 [0:NSA-1], rxd1 [0:NSA-1], rxd2 [0:NSA-1], rxd3 [0:NSA-1], rxd4 [0:NSA-1], rxd5 [0:NSA-1];
  /* verilator tracing_off */
  integer r;
  /* verilator tracing_on */
  always @* begin
    for (r = 0; r < NW; r = r + 1) begin
      rxa0[`CODI_W(r)] = receive(txa1[`CODI_WO(r, OX)], txa1[`CODI_WO(r, OX1)], RX) &
                         mask_px[`CODI_W(r)];
      rxa1[`CODI_W(r)] = receive(txa0[`CODI_WO(r, OMX)], txa0[`CODI_WO(r, OMX1)], RMX) &
                         mask_mx[`CODI_W(r)];
      rxa2[`CODI_W(r)] = receive(txa3[`CODI_WO(r, OY)], txa3[`CODI_WO(r, OY1)], RY) &
                         mask_py[`CODI_W(r)];
      rxa3[`CODI_W(r)] = receive(txa2[`CODI_WO(r, OMY)], txa2[`CODI_WO(r, OMY1)], RMY) &
                         mask_my[`CODI_W(r)];
      rxa4[`CODI_W(r)] = receive(txa5[`CODI_WO(r, OZ)], txa5[`CODI_WO(r, OZ1)], RZ);
      rxa5[`CODI_W(r)] = receive(txa4[`CODI_WO(r, OMZ)], txa4[`CODI_WO(r, OMZ1)], RMZ);
      rxd0[`CODI_W(r)] = receive(txd1[`CODI_WO(r, OX)], txd1[`CODI_WO(r, OX1)], RX) &
                         mask_px[`CODI_W(r)];
      rxd1[`CODI_W(r)] = receive(txd0[`CODI_WO(r, OMX)], txd0[`CODI_WO(r, OMX1)], RMX) &
                         mask_mx[`CODI_W(r)];
      rxd2[`CODI_W(r)] = receive(txd3[`CODI_WO(r, OY)], txd3[`CODI_WO(r, OY1)], RY) &
                         mask_py[`CODI_W(r)];
      rxd3[`CODI_W(r)] = receive(txd2[`CODI_WO(r, OMY)], txd2[`CODI_WO(r, OMY1)], RMY) &
                         mask_my[`CODI_W(r)];
      rxd4[`CODI_W(r)] = receive(txd5[`CODI_WO(r, OZ)], txd5[`CODI_WO(r, OZ1)], RZ);
      rxd5[`CODI_W(r)] = receive(txd4[`CODI_WO(r, OMZ)], txd4[`CODI_WO(r, OMZ1)], RMZ);
    end
  end

  ///////////////////////////////////////////////
  // Next state: type and gate (load, growth)  //
  ///////////////////////////////////////////////
  /* verilator tracing_off */
  reg [63:0] blank, ga0, ga1, ga2, ga3, ga4, ga5, gd0, gd1, gd2, gd3, gd4, gd5;
  reg [63:0] any_a, two_a, any_d, two_d, new_a, new_d;
  reg        grew;
  integer v;
  /* verilator tracing_on */
  always @* begin
    grew = 1'b0;
    case (op_i)
      OP_LOAD:
        // K != 0: NEURON with gate 2*(K-1); otherwise BLANK with gate 0. The cells past the
        // grid's end in the last word stay BLANK whatever their (never written) genes hold.
        for (v = 0; v < NW; v = v + 1) begin
          t0_d[`CODI_W(v)] = (k0_q[`CODI_W(v)] | k1_q[`CODI_W(v)]) & mask_in[`CODI_W(v)];
          t1_d[`CODI_W(v)] = 64'd0;
          g0_d[`CODI_W(v)] = 64'd0;
          g1_d[`CODI_W(v)] = k1_q[`CODI_W(v)] & ~k0_q[`CODI_W(v)] & mask_in[`CODI_W(v)];
          g2_d[`CODI_W(v)] = k1_q[`CODI_W(v)] & k0_q[`CODI_W(v)] & mask_in[`CODI_W(v)];
        end
      OP_GROW:
        for (v = 0; v < NW; v = v + 1) begin
          // cells past the grid's end never grow
          blank = blank_of(t1_q[`CODI_W(v)], t0_q[`CODI_W(v)]) & mask_in[`CODI_W(v)];
          ga0 = rxa0[`CODI_W(v)];
          ga1 = rxa1[`CODI_W(v)];
          ga2 = rxa2[`CODI_W(v)];
          ga3 = rxa3[`CODI_W(v)];
          ga4 = rxa4[`CODI_W(v)];
          ga5 = rxa5[`CODI_W(v)];
          gd0 = rxd0[`CODI_W(v)];
          gd1 = rxd1[`CODI_W(v)];
          gd2 = rxd2[`CODI_W(v)];
          gd3 = rxd3[`CODI_W(v)];
          gd4 = rxd4[`CODI_W(v)];
          gd5 = rxd5[`CODI_W(v)];
          // A BLANK cell with exactly one axon signal becomes AXON; with no axon signal and
          // exactly one dendrite signal, DENDRITE. Its gate is the signal's direction.
          any_a = ga0 | ga1 | ga2 | ga3 | ga4 | ga5;
          two_a = (ga0 & ga1) | ((ga0 | ga1) & ga2) | ((ga0 | ga1 | ga2) & ga3) |
                  ((ga0 | ga1 | ga2 | ga3) & ga4) | ((ga0 | ga1 | ga2 | ga3 | ga4) & ga5);
          any_d = gd0 | gd1 | gd2 | gd3 | gd4 | gd5;
          two_d = (gd0 & gd1) | ((gd0 | gd1) & gd2) | ((gd0 | gd1 | gd2) & gd3) |
                  ((gd0 | gd1 | gd2 | gd3) & gd4) | ((gd0 | gd1 | gd2 | gd3 | gd4) & gd5);
          new_a = blank & any_a & ~two_a;
          new_d = blank & ~any_a & any_d & ~two_d;
          t1_d[`CODI_W(v)] = t1_q[`CODI_W(v)] | new_a | new_d;
          t0_d[`CODI_W(v)] = t0_q[`CODI_W(v)] | new_d;
          g0_d[`CODI_W(v)] = g0_q[`CODI_W(v)] | (new_a & (ga1 | ga3 | ga5)) |
                             (new_d & (gd1 | gd3 | gd5));
          g1_d[`CODI_W(v)] = g1_q[`CODI_W(v)] | (new_a & (ga2 | ga3)) | (new_d & (gd2 | gd3));
          g2_d[`CODI_W(v)] = g2_q[`CODI_W(v)] | (new_a & (ga4 | ga5)) | (new_d & (gd4 | gd5));
          grew = grew | (|(new_a | new_d));
        end
      default:
        for (v = 0; v < NW; v = v + 1) begin
          t0_d[`CODI_W(v)] = t0_q[`CODI_W(v)];
          t1_d[`CODI_W(v)] = t1_q[`CODI_W(v)];
          g0_d[`CODI_W(v)] = g0_q[`CODI_W(v)];
          g1_d[`CODI_W(v)] = g1_q[`CODI_W(v)];
          g2_d[`CODI_W(v)] = g2_q[`CODI_W(v)];
        end
    endcase
  end

  //////////////////////////////////////////////////////
  // Next state: signal and counter (load, signaling) //
  //////////////////////////////////////////////////////
  /* verilator tracing_off */
  reg [63:0] neuron, axon, dend, sa0, sa1, sa2, sa3, sa4, sa5, lat_x, lat_y, lat_z;
  reg [63:0] from_gate, dend_sig, spike;
  reg [63:0] e0, e1, e2, e3, e4, e5, i0, i1, i2, i3, i4, i5, pe0, pe1, pe2, pn0, pn1, pn2;
  reg [63:0] u0, u1, u2, u3, u4, s0, s1, s2, s3, s4, c, gt, fire, sat, keep;
  integer s;
  /* verilator tracing_on */
  always @* begin
    case (op_i)
      OP_LOAD:
        for (s = 0; s < NW; s = s + 1) begin
          sig_d[`CODI_W(s)] = 64'd0;
          a0_d[`CODI_W(s)] = 64'd0;
          a1_d[`CODI_W(s)] = 64'd0;
          a2_d[`CODI_W(s)] = 64'd0;
          a3_d[`CODI_W(s)] = 64'd0;
        end
      OP_SIGNAL:
        for (s = 0; s < NW; s = s + 1) begin
          neuron = neuron_of(t1_q[`CODI_W(s)], t0_q[`CODI_W(s)]);
          axon = axon_of(t1_q[`CODI_W(s)], t0_q[`CODI_W(s)]);
          dend = dend_of(t1_q[`CODI_W(s)], t0_q[`CODI_W(s)]);
          sa0 = rxa0[`CODI_W(s)];
          sa1 = rxa1[`CODI_W(s)];
          sa2 = rxa2[`CODI_W(s)];
          sa3 = rxa3[`CODI_W(s)];
          sa4 = rxa4[`CODI_W(s)];
          sa5 = rxa5[`CODI_W(s)];
          // AXON: its parent's signal. DENDRITE: XOR (or OR) of all inputs but the parent's.
          from_gate = (gate_is(g2_q[`CODI_W(s)], g1_q[`CODI_W(s)], g0_q[`CODI_W(s)], 0) & sa0) |
                      (gate_is(g2_q[`CODI_W(s)], g1_q[`CODI_W(s)], g0_q[`CODI_W(s)], 1) & sa1) |
                      (gate_is(g2_q[`CODI_W(s)], g1_q[`CODI_W(s)], g0_q[`CODI_W(s)], 2) & sa2) |
                      (gate_is(g2_q[`CODI_W(s)], g1_q[`CODI_W(s)], g0_q[`CODI_W(s)], 3) & sa3) |
                      (gate_is(g2_q[`CODI_W(s)], g1_q[`CODI_W(s)], g0_q[`CODI_W(s)], 4) & sa4) |
                      (gate_is(g2_q[`CODI_W(s)], g1_q[`CODI_W(s)], g0_q[`CODI_W(s)], 5) & sa5);
          if (dendrite_or_i) dend_sig = (sa0 | sa1 | sa2 | sa3 | sa4 | sa5) & ~from_gate;
          else dend_sig = sa0 ^ sa1 ^ sa2 ^ sa3 ^ sa4 ^ sa5 ^ from_gate;
          // NEURON: s = acc + (excitatory inputs) - (inhibitory inputs) over the four faces
          // off its axon axis; it fires when s > T and saturates at -8 when s < -8. An inject
          // bit fires it; a clamp bit silences and resets it, inject or not.
          lat_x = neuron & (g2_q[`CODI_W(s)] | g1_q[`CODI_W(s)]);
          lat_y = neuron & ~g1_q[`CODI_W(s)];
          lat_z = neuron & ~g2_q[`CODI_W(s)];
          e0 = sa0 & lat_x & m0_q[`CODI_W(s)];
          e1 = sa1 & lat_x & m1_q[`CODI_W(s)];
          e2 = sa2 & lat_y & m2_q[`CODI_W(s)];
          e3 = sa3 & lat_y & m3_q[`CODI_W(s)];
          e4 = sa4 & lat_z & m4_q[`CODI_W(s)];
          e5 = sa5 & lat_z & m5_q[`CODI_W(s)];
          i0 = sa0 & lat_x & ~m0_q[`CODI_W(s)];
          i1 = sa1 & lat_x & ~m1_q[`CODI_W(s)];
          i2 = sa2 & lat_y & ~m2_q[`CODI_W(s)];
          i3 = sa3 & lat_y & ~m3_q[`CODI_W(s)];
          i4 = sa4 & lat_z & ~m4_q[`CODI_W(s)];
          i5 = sa5 & lat_z & ~m5_q[`CODI_W(s)];
          // population counts (at most four are set): pe = #excitatory, pn = #inhibitory
          {pe0, pe1, pe2} = count6(e0, e1, e2, e3, e4, e5);
          {pn0, pn1, pn2} = count6(i0, i1, i2, i3, i4, i5);
          // u = acc (sign-extended to five bits) + pe
          u0 = a0_q[`CODI_W(s)] ^ pe0;
          c = a0_q[`CODI_W(s)] & pe0;
          u1 = xor3(a1_q[`CODI_W(s)], pe1, c);
          c = maj3(a1_q[`CODI_W(s)], pe1, c);
          u2 = xor3(a2_q[`CODI_W(s)], pe2, c);
          c = maj3(a2_q[`CODI_W(s)], pe2, c);
          u3 = a3_q[`CODI_W(s)] ^ c;
          c = a3_q[`CODI_W(s)] & c;
          u4 = a3_q[`CODI_W(s)] ^ c;
          // s = u - pn = u + ~pn + 1, five bits
          s0 = u0 ^ pn0;
          c = u0 | ~pn0;
          s1 = xor3(u1, ~pn1, c);
          c = maj3(u1, ~pn1, c);
          s2 = xor3(u2, ~pn2, c);
          c = maj3(u2, ~pn2, c);
          s3 = ~(u3 ^ c);
          c = u3 | c;
          s4 = ~(u4 ^ c);
          // s > T: s is non-negative and its low four bits exceed {0, T}
          gt = s0 & ~{64{threshold_i[0]}};
          gt = (s1 & ~{64{threshold_i[1]}}) | (~(s1 ^ {64{threshold_i[1]}}) & gt);
          gt = (s2 & ~{64{threshold_i[2]}}) | (~(s2 ^ {64{threshold_i[2]}}) & gt);
          gt = s3 | gt;
          fire = ~s4 & gt;
          sat = s4 & ~s3;
          spike = neuron & ~clamp_q[`CODI_W(s)] & (inj_q[`CODI_W(s)] | fire);
          keep = neuron & ~clamp_q[`CODI_W(s)] & ~spike;
          sig_d[`CODI_W(s)] = (axon & from_gate) | (dend & dend_sig) | spike;
          a0_d[`CODI_W(s)] = keep & ~sat & s0;
          a1_d[`CODI_W(s)] = keep & ~sat & s1;
          a2_d[`CODI_W(s)] = keep & ~sat & s2;
          a3_d[`CODI_W(s)] = keep & (sat | s3);
        end
      default:
        for (s = 0; s < NW; s = s + 1) begin
          sig_d[`CODI_W(s)] = sig_q[`CODI_W(s)];
          a0_d[`CODI_W(s)] = a0_q[`CODI_W(s)];
          a1_d[`CODI_W(s)] = a1_q[`CODI_W(s)];
          a2_d[`CODI_W(s)] = a2_q[`CODI_W(s)];
          a3_d[`CODI_W(s)] = a3_q[`CODI_W(s)];
        end
    endcase
  end

  assign grew_o = grew;

  // What the cells at the tile's ends send, for the tiles beside it.
  genvar ge;
  generate
    for (ge = 0; ge < 2 * PAD; ge = ge + 1) begin : g_edge
      localparam integer J = ge < PAD ? ge : NW - 2 * PAD + ge;  // the tile's word
      if (Shared != 0 && J >= 0 && J < NW) begin : g_word
        assign edge_o[64*(2*PAD*0+ge)+:64] = txa0[J+PAD];
        assign edge_o[64*(2*PAD*1+ge)+:64] = txa1[J+PAD];
        assign edge_o[64*(2*PAD*2+ge)+:64] = txa2[J+PAD];
        assign edge_o[64*(2*PAD*3+ge)+:64] = txa3[J+PAD];
        assign edge_o[64*(2*PAD*4+ge)+:64] = txa4[J+PAD];
        assign edge_o[64*(2*PAD*5+ge)+:64] = txa5[J+PAD];
        assign edge_o[64*(2*PAD*6+ge)+:64] = txd0[J+PAD];
        assign edge_o[64*(2*PAD*7+ge)+:64] = txd1[J+PAD];
        assign edge_o[64*(2*PAD*8+ge)+:64] = txd2[J+PAD];
        assign edge_o[64*(2*PAD*9+ge)+:64] = txd3[J+PAD];
        assign edge_o[64*(2*PAD*10+ge)+:64] = txd4[J+PAD];
        assign edge_o[64*(2*PAD*11+ge)+:64] = txd5[J+PAD];
      end else begin : g_none
        assign edge_o[64*(2*PAD*0+ge)+:64] = 64'd0;
        assign edge_o[64*(2*PAD*1+ge)+:64] = 64'd0;
        assign edge_o[64*(2*PAD*2+ge)+:64] = 64'd0;
        assign edge_o[64*(2*PAD*3+ge)+:64] = 64'd0;
        assign edge_o[64*(2*PAD*4+ge)+:64] = 64'd0;
        assign edge_o[64*(2*PAD*5+ge)+:64] = 64'd0;
        assign edge_o[64*(2*PAD*6+ge)+:64] = 64'd0;
        assign edge_o[64*(2*PAD*7+ge)+:64] = 64'd0;
        assign edge_o[64*(2*PAD*8+ge)+:64] = 64'd0;
        assign edge_o[64*(2*PAD*9+ge)+:64] = 64'd0;
        assign edge_o[64*(2*PAD*10+ge)+:64] = 64'd0;
        assign edge_o[64*(2*PAD*11+ge)+:64] = 64'd0;
      end
    end
  endgenerate

endmodule

`undef CODI_W
`undef CODI_WO
`resetall
