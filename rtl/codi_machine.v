// codi_machine.v: the CoDi-1Bit machine: an X*Y*Z cell array updated one whole CA step per
// clock, with the host interface a board's host drives.
//
// Structure. The cells are stored 64 to a word in index order (i = x + X*(y + Y*z), spec
// section 1), and the words are split into tiles (codi_tile.v) of TileWords words each: a
// tile holds its cells' registers and the whole cell rule, and reads what the cells beyond
// its ends send through its halo inputs, wired here from the other tiles (zeros beyond the
// array's ends). This module holds the command and config registers and the readout's last
// two stages.
//
// Host interface. One command per clock on op_i/addr_i/data_i (codes in codi_defs.vh); a
// command is registered at a rising edge and executed at the next, so its effect is visible
// two rising edges after it is presented, and commands may follow each other back to back.
//   - gene load path: OP_GENE writes the gene byte data[7:0] of cell addr; OP_LOAD then sets
//     every cell's state from its gene (spec section 4). Genes persist: OP_LOAD restarts them.
//   - step control: OP_GROW and OP_SIGNAL run one step of the whole array; changed_o is 1
//     after an OP_GROW in which some cell grew, 0 after one in which none did, and after OP_LOAD.
//   - inject: OP_INJECT writes the inject bits of cells 64*addr .. 64*addr+63 from data[63:0]
//     (bit j is cell 64*addr+j); the next OP_SIGNAL uses and clears them. They act on NEURON
//     cells only.
//   - clamp: OP_CLAMP writes the clamp bits of cells 64*addr .. 64*addr+63 from data[63:0]; a
//     clamped NEURON ends every OP_SIGNAL with sig 0 and acc 0, inject or not, until the bits
//     are written again; OP_LOAD clears them (spec section 7, for lesion studies).
//   - config: OP_CONFIG sets the threshold (data[2:0]) and the dendrite mode (data[3]).
//   - readout: rd_word_o is the canonical 10-bit word (spec section 3) of cell rd_addr_i; 0
//     beyond the array. It is a pipeline of three registered stages, each a multiplexer of at
//     most 64 inputs (the bit within a word, the word within a group of 64 words, the group),
//     so the word of the address presented before rising edge k is on rd_word_o after edge
//     k + 2, and a new address may follow every clock. It reads the state as it was at edge k.
//
// Reset policy. rst_i (synchronous, active high) resets the command pipeline (to OP_NOP), the
// threshold and dendrite mode (to the parameters) and changed_o. The cell registers (state,
// genes, inject and clamp bits) and the readout pipeline have no reset: OP_LOAD sets every
// cell's state from its gene and clears its inject and clamp bits, so the host's sequence after
// power-up is reset, genes, OP_LOAD; until then the cells hold whatever they powered up with.
// Resetting 20 flip-flops per cell would add a reset net to every one of them and buy nothing
// that OP_LOAD does not already do.
`resetall
`timescale 1ns / 1ps
`default_nettype none

module codi_machine #(
  // Array size in cells along x, y and z, each 1..64.
  parameter integer X = 5,
  parameter integer Y = 5,
  parameter integer Z = 5,
  // Reset value of the neuron threshold T (0..6): a neuron fires when its sum exceeds T.
  parameter integer Threshold = 2,
  // Reset value of the dendrite combine mode: 0 XOR (CoDi-1Bit), 1 OR.
  parameter integer DendriteOr = 0,
  // Words (of 64 cells) per tile; 0: the whole array is one tile. The behaviour is the same
  // for every value. One tile is what a simulator runs fastest (its word loops cover the
  // array). Tiles of one word make a hierarchical design of identical modules (one per
  // position of the word in the grid's rows and slices): synthesis then builds each once, and
  // a gate-level netlist stays small enough for a simulator to compile quickly. The halo
  // wiring grows with the tiles times X*Y/64, so large arrays are best left in one tile.
  parameter integer TileWords = 0,
  // Width of a cell address (derived; do not override).
  parameter integer AddrW = (X * Y * Z > 1) ? $clog2(X * Y * Z) : 1
) (
  input  wire             clk_i,
  input  wire             rst_i,      // synchronous, active high; the command and config registers
  input  wire [2:0]       op_i,
  input  wire [AddrW-1:0] addr_i,
  input  wire [63:0]      data_i,
  output wire             changed_o,
  input  wire [AddrW-1:0] rd_addr_i,
  output wire [9:0]       rd_word_o   // the word of rd_addr_i three rising edges earlier
);
`include "codi_defs.vh"

  localparam integer N = X * Y * Z;                       // cells
  localparam integer NW = (N + 63) / 64;                  // words per plane
  localparam integer PAD = X * Y / 64 + 2;                // halo words on each side of a tile
  localparam integer TW = (TileWords < 1 || TileWords > NW) ? NW : TileWords;  // words per tile
  localparam integer NT = (NW + TW - 1) / TW;             // tiles

`ifdef VERILATOR
  generate
    if (X < 1 || X > 64 || Y < 1 || Y > 64 || Z < 1 || Z > 64) begin : g_bad_size
      $error("codi_machine: X, Y and Z must each be 1..64");
    end
    if (Threshold < 0 || Threshold > 6) begin : g_bad_threshold
      $error("codi_machine: Threshold must be 0..6");
    end
    if (DendriteOr < 0 || DendriteOr > 1) begin : g_bad_dendrite
      $error("codi_machine: DendriteOr must be 0 or 1");
    end
    if (TileWords < 0) begin : g_bad_tile
      $error("codi_machine: TileWords must be 0 or more");
    end
  endgenerate
`endif

  ///////////////////////////////
  // Command and config state  //
  ///////////////////////////////
  reg [2:0]       op_q, op_d;
  reg [AddrW-1:0] addr_q, addr_d;
  reg [63:0]      data_q, data_d;
  reg [2:0]       threshold_q, threshold_d;
  reg             dendrite_or_q, dendrite_or_d;
  reg             changed_q, changed_d;
  wire            grew;        // some cell grew (in an OP_GROW)

  always @* begin
    op_d = op_i;
    addr_d = addr_i;
    data_d = data_i;
    threshold_d = threshold_q;
    dendrite_or_d = dendrite_or_q;
    changed_d = changed_q;
    case (op_q)
      OP_CONFIG: begin
        threshold_d = data_q[2:0];
        dendrite_or_d = data_q[3];
      end
      OP_LOAD: changed_d = 1'b0;
      OP_GROW: changed_d = grew;
      default: ;
    endcase
  end

  always @(posedge clk_i) begin
    if (rst_i) begin
      op_q <= OP_NOP;
      addr_q <= {AddrW{1'b0}};
      data_q <= 64'd0;
      threshold_q <= Threshold[2:0];
      dendrite_or_q <= (DendriteOr != 0);
      changed_q <= 1'b0;
    end else begin
      op_q <= op_d;
      addr_q <= addr_d;
      data_q <= data_d;
      threshold_q <= threshold_d;
      dendrite_or_q <= dendrite_or_d;
      changed_q <= changed_d;
    end
  end

  assign changed_o = changed_q;

  wire [31:0] op_addr = {{(32 - AddrW) {1'b0}}, addr_q};
  wire [31:0] rd_addr = {{(32 - AddrW) {1'b0}}, rd_addr_i};

  /////////////
  // Tiles   //
  /////////////
  // edges[t]: what the cells at tile t's ends send (codi_tile.v's edge_o), from which the
  // halos of the tiles beside it are wired. rd1_*: the readout's first stage, bit w for word w,
  // zero past the last word up to whole groups of 64 words.
  localparam integer NG = (NW + 63) / 64;  // groups of 64 words, 1..64
  wire [64*12*2*PAD-1:0] edges [0:NT-1];
  wire [NT-1:0] tile_grew;
  wire [64*NG-1:0] rd1_t0, rd1_t1, rd1_g0, rd1_g1, rd1_g2, rd1_sig, rd1_a0, rd1_a1, rd1_a2, rd1_a3;
  wire gene_we = op_q == OP_GENE && op_addr < N;
  assign grew = |tile_grew;
  genvar gb, gi, gp, gh;
  generate
    // the tiles, generated in blocks of 64 to keep each loop short
    for (gb = 0; gb < (NT + 63) / 64; gb = gb + 1) begin : g_block
      for (gi = 0; gi < 64; gi = gi + 1) begin : g_tile
        if (gb * 64 + gi < NT) begin : g_used
          localparam integer W0 = (gb * 64 + gi) * TW;              // its first word
          localparam integer K = (NW - W0 < TW) ? NW - W0 : TW;     // its words
          localparam integer C = (N - 64 * W0 < 64 * K) ? N - 64 * W0 : 64 * K;  // its cells
          wire [64*12*PAD-1:0] halo_lo, halo_hi;
          for (gp = 0; gp < 12; gp = gp + 1) begin : g_plane
            for (gh = 0; gh < PAD; gh = gh + 1) begin : g_halo
              // the words PAD - gh before the tile and gh after it, zero beyond the array:
              // word g is word o of tile u, which is at one of u's ends (a tile of fewer than
              // PAD words lies between the two only when every tile has fewer), its first PAD
              // words (edge word o) or its last PAD words (edge word o - KU + 2*PAD)
              localparam integer GL = W0 - PAD + gh, UL = GL / TW, OL = GL - UL * TW;
              localparam integer KL = (NW - UL * TW < TW) ? NW - UL * TW : TW;
              localparam integer EL = OL < PAD ? OL : OL - KL + 2 * PAD;
              localparam integer GH = W0 + K + gh, UH = GH / TW, OH = GH - UH * TW;
              localparam integer KH = (NW - UH * TW < TW) ? NW - UH * TW : TW;
              localparam integer EH = OH < PAD ? OH : OH - KH + 2 * PAD;
              if (GL >= 0) begin : g_lo
                assign halo_lo[64*(PAD*gp+gh)+:64] = edges[UL][64*(2*PAD*gp+EL)+:64];
              end else begin : g_lo_zero
                assign halo_lo[64*(PAD*gp+gh)+:64] = 64'd0;
              end
              if (GH < NW) begin : g_hi
                assign halo_hi[64*(PAD*gp+gh)+:64] = edges[UH][64*(2*PAD*gp+EH)+:64];
              end else begin : g_hi_zero
                assign halo_hi[64*(PAD*gp+gh)+:64] = 64'd0;
              end
            end
          end
          codi_tile #(
            .X(X), .Y(Y), .Words(K), .PhaseX((64 * W0) % X), .PhaseY(((64 * W0) / X) % Y),
            .Cells(C), .Shared(NT > 1 ? 1 : 0)
          ) u_tile (
            .clk_i(clk_i), .op_i(op_q), .addr_i(op_addr), .data_i(data_q), .gene_we_i(gene_we),
            .word_i(W0), .threshold_i(threshold_q), .dendrite_or_i(dendrite_or_q),
            .rd_bit_i(rd_addr[5:0]), .halo_lo_i(halo_lo), .halo_hi_i(halo_hi), .edge_o(edges[gb*64+gi]),
            .grew_o(tile_grew[gb*64+gi]), .rd1_t0_o(rd1_t0[W0+:K]), .rd1_t1_o(rd1_t1[W0+:K]),
            .rd1_g0_o(rd1_g0[W0+:K]), .rd1_g1_o(rd1_g1[W0+:K]), .rd1_g2_o(rd1_g2[W0+:K]),
            .rd1_sig_o(rd1_sig[W0+:K]), .rd1_a0_o(rd1_a0[W0+:K]), .rd1_a1_o(rd1_a1[W0+:K]),
            .rd1_a2_o(rd1_a2[W0+:K]), .rd1_a3_o(rd1_a3[W0+:K])
          );
        end
      end
    end
    if (64 * NG > NW) begin : g_rd1_pad
      localparam integer P = 64 * NG - NW;
      assign rd1_t0[NW+:P] = {P{1'b0}};
      assign rd1_t1[NW+:P] = {P{1'b0}};
      assign rd1_g0[NW+:P] = {P{1'b0}};
      assign rd1_g1[NW+:P] = {P{1'b0}};
      assign rd1_g2[NW+:P] = {P{1'b0}};
      assign rd1_sig[NW+:P] = {P{1'b0}};
      assign rd1_a0[NW+:P] = {P{1'b0}};
      assign rd1_a1[NW+:P] = {P{1'b0}};
      assign rd1_a2[NW+:P] = {P{1'b0}};
      assign rd1_a3[NW+:P] = {P{1'b0}};
    end
  endgenerate

  //////////////
  // Readout  //
  //////////////
  // Stage 1 (in the tiles): bit rd_addr[5:0] of every word. Stage 2: in every
  // group of 64 words, word rd_addr[11:6]. Stage 3: group rd_addr[17:12], or 0 beyond the
  // array. The address parts and the in-array flag travel down the pipeline beside the data.
  reg  [11:0] rd1_sel_q;
  reg  [5:0]  rd2_sel_q;
  reg         rd1_in_q, rd2_in_q;
  reg  [9:0]  rd2_q [0:NG-1];
  reg  [9:0]  rd3_q;
  reg  [9:0]  rd2_d [0:NG-1];
  reg  [9:0]  rd3_d;
  /* verilator tracing_off */
  reg  [63:0] col;
  integer     q, f;
  /* verilator tracing_on */
  // Bit i of a 64-bit vector: a 64:1 multiplexer.
  function pick(input [63:0] vec, input [5:0] i);
    pick = vec[i];
  endfunction
  always @* begin
    for (q = 0; q < NG; q = q + 1) begin
      rd2_d[q] = {pick(rd1_a3[64*q+:64], rd1_sel_q[5:0]), pick(rd1_a2[64*q+:64], rd1_sel_q[5:0]),
                  pick(rd1_a1[64*q+:64], rd1_sel_q[5:0]), pick(rd1_a0[64*q+:64], rd1_sel_q[5:0]),
                  pick(rd1_sig[64*q+:64], rd1_sel_q[5:0]), pick(rd1_g2[64*q+:64], rd1_sel_q[5:0]),
                  pick(rd1_g1[64*q+:64], rd1_sel_q[5:0]), pick(rd1_g0[64*q+:64], rd1_sel_q[5:0]),
                  pick(rd1_t1[64*q+:64], rd1_sel_q[5:0]), pick(rd1_t0[64*q+:64], rd1_sel_q[5:0])};
    end
    for (f = 0; f < 10; f = f + 1) begin
      col = 64'd0;
      for (q = 0; q < NG; q = q + 1) col[q] = rd2_q[q][f];
      rd3_d[f] = rd2_in_q & pick(col, rd2_sel_q);
    end
  end
  genvar gg;
  generate
    for (gg = 0; gg < NG; gg = gg + 1) begin : g_group
      always @(posedge clk_i) rd2_q[gg] <= rd2_d[gg];
    end
  endgenerate
  always @(posedge clk_i) begin
    rd1_sel_q <= rd_addr[17:6];
    rd1_in_q <= rd_addr < N;
    rd2_sel_q <= rd1_sel_q[11:6];
    rd2_in_q <= rd1_in_q;
    rd3_q <= rd3_d;
  end
  assign rd_word_o = rd3_q;

endmodule

`resetall
