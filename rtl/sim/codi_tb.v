// codi_tb.v: a simulation testbench for any simulator (Icarus Verilog here): it drives
// codi_machine through its host interface only, as a board's host would, and writes the state
// dump in the spec's format (section 9), so the result can be compared with any engine's.
//
// Plusargs: +genome=FILE (a genome as codi writes it: "codi-genome 1", "size X Y Z", then the
// genes in hex, without comments), +inject=FILE (lines "step cell", one inject bit each; may
// be empty), +clamp=FILE (lines "step cell": before signaling step `step` the clamp bits become
// exactly the cells listed for that step, a cell of -1 listing none; may be empty),
// +signal=N (signaling steps after growth), +threshold=T, +dendrite=0|1 (XOR|OR),
// +dump=FILE; +grow=N: at most N growth steps (default: until one changes nothing, at most
// X*Y*Z + 1); +trace=FILE: also the state dump after loading and after every growth and
// signaling step, one after another (codi regress compares them step by step). Parameters
// X, Y, Z: the grid, as the genome's size; TileWords: the machine's tiling. With CODI_NETLIST
// defined, the machine is a gate-level netlist of that size (Yosys write_verilog).
`resetall
`timescale 1ns / 1ps
`default_nettype none

module codi_tb #(
  parameter integer X = 5,
  parameter integer Y = 5,
  parameter integer Z = 5,
  // The machine's TileWords (0: one tile); not used with CODI_NETLIST.
  parameter integer TileWords = 0
);
  localparam integer N = X * Y * Z;
  localparam integer NW = (N + 63) / 64;
  localparam integer AddrW = (N > 1) ? $clog2(N) : 1;
  localparam integer MaxPairs = 65536;
  localparam integer ReadLatency = 3;  // rising edges from rd_addr_i to rd_word_o
`include "codi_defs.vh"

  reg clk = 1'b0, rst = 1'b1;
  reg [2:0] op = OP_NOP;
  reg [AddrW-1:0] addr = {AddrW{1'b0}}, rd = {AddrW{1'b0}};
  reg [63:0] data = 64'd0;
  wire changed;
  wire [9:0] word;

  // CODI_NETLIST: the machine is a synthesized netlist of this size, without parameters.
`ifdef CODI_NETLIST
  codi_machine dut (
`else
  codi_machine #(.X(X), .Y(Y), .Z(Z), .TileWords(TileWords)) dut (
`endif
    .clk_i(clk), .rst_i(rst), .op_i(op), .addr_i(addr), .data_i(data),
    .changed_o(changed), .rd_addr_i(rd), .rd_word_o(word)
  );

  // One clock: rising edge, then falling edge. The inputs change only while the clock is low,
  // never in the time step of a rising edge, so no simulator can see a race.
  task tick;
    begin
      #1 clk = 1'b1;
      #1 clk = 1'b0;
    end
  endtask
  // A command for one clock; it executes at the following rising edge.
  task issue(input [2:0] o, input integer a, input [63:0] d);
    begin
      op = o;
      addr = a[AddrW-1:0];
      data = d;
      tick;
    end
  endtask
  // An idle clock, so that the last command has executed.
  task flush;
    begin
      op = OP_NOP;
      tick;
    end
  endtask

  integer fd, i, k, n_pairs, steps, threshold, dendrite, grown, got, step_no, cell_no;
  integer trace_fd, grow_cap, r, w;
  integer pair_step [0:MaxPairs-1];
  integer pair_cell [0:MaxPairs-1];
  integer n_clamps, clamp_now;
  integer clamp_step [0:MaxPairs-1];
  integer clamp_cell [0:MaxPairs-1];
  reg [63:0] inj [0:NW-1];
  reg [63:0] clamp [0:NW-1];
  reg [8*256-1:0] path;
  reg [8*32-1:0] magic;
  integer version, sx, sy, sz;
  reg [7:0] gene;

  // The state dump to file f, one x-row per line: one address per clock into the readout
  // pipeline, each word ReadLatency rising edges after its address.
  task dump_state(input integer f);
    begin
      $fwrite(f, "codi-state 1\nsize %0d %0d %0d\n", X, Y, Z);
      for (r = 0; r < N + ReadLatency - 1; r = r + 1) begin
        if (r < N) rd = r[AddrW-1:0];
        tick;
        w = r - (ReadLatency - 1);
        if (w >= 0) $fwrite(f, "%03h%s", word, ((w + 1) % X == 0) ? "\n" : " ");
      end
    end
  endtask
  // The state after a step, to the trace (when there is one).
  task trace_step;
    begin
      if (trace_fd != 0) begin
        flush;
        dump_state(trace_fd);
      end
    end
  endtask

  initial begin
    if (!$value$plusargs("signal=%d", steps)) steps = 0;
    if (!$value$plusargs("grow=%d", grow_cap)) grow_cap = N + 1;
    trace_fd = 0;
    if ($value$plusargs("trace=%s", path)) begin
      trace_fd = $fopen(path, "w");
      if (trace_fd == 0) $fatal(1, "codi_tb: cannot write the trace");
    end
    if (!$value$plusargs("threshold=%d", threshold)) threshold = 2;
    if (!$value$plusargs("dendrite=%d", dendrite)) dendrite = 0;
    tick;
    rst = 1'b0;
    issue(OP_CONFIG, 0, {60'd0, dendrite[0], threshold[2:0]});
    // The genome.
    if (!$value$plusargs("genome=%s", path)) $fatal(1, "codi_tb: +genome=FILE missing");
    fd = $fopen(path, "r");
    if (fd == 0) $fatal(1, "codi_tb: cannot open the genome");
    got = $fscanf(fd, "%s %d\n", magic, version);
    got = $fscanf(fd, "%s %d %d %d\n", magic, sx, sy, sz);
    if (sx != X || sy != Y || sz != Z) $fatal(1, "codi_tb: the genome's size is not X Y Z");
    for (i = 0; i < N; i = i + 1) begin
      got = $fscanf(fd, "%h", gene);
      if (got != 1) $fatal(1, "codi_tb: the genome ends early");
      issue(OP_GENE, i, {56'd0, gene});
    end
    $fclose(fd);
    // The inject pairs.
    n_pairs = 0;
    if ($value$plusargs("inject=%s", path)) begin
      fd = $fopen(path, "r");
      if (fd == 0) $fatal(1, "codi_tb: cannot open the inject pairs");
      while ($fscanf(fd, "%d %d\n", step_no, cell_no) == 2 && n_pairs < MaxPairs) begin
        pair_step[n_pairs] = step_no;
        pair_cell[n_pairs] = cell_no;
        n_pairs = n_pairs + 1;
      end
      $fclose(fd);
    end
    // The clamp schedule.
    n_clamps = 0;
    if ($value$plusargs("clamp=%s", path)) begin
      fd = $fopen(path, "r");
      if (fd == 0) $fatal(1, "codi_tb: cannot open the clamp schedule");
      while ($fscanf(fd, "%d %d\n", step_no, cell_no) == 2 && n_clamps < MaxPairs) begin
        clamp_step[n_clamps] = step_no;
        clamp_cell[n_clamps] = cell_no;
        n_clamps = n_clamps + 1;
      end
      $fclose(fd);
    end
    issue(OP_LOAD, 0, 64'd0);
    trace_step;
    // Growth until a step changes nothing.
    grown = 0;
    for (i = 0; i < grow_cap && !grown; i = i + 1) begin
      issue(OP_GROW, 0, 64'd0);
      flush;
      grown = !changed;
      trace_step;
    end
    // Signaling, with the inject bits of each step.
    for (i = 0; i < steps; i = i + 1) begin
      clamp_now = 0;
      for (k = 0; k < NW; k = k + 1) clamp[k] = 64'd0;
      for (k = 0; k < n_clamps; k = k + 1) begin
        if (clamp_step[k] == i) begin
          clamp_now = 1;
          if (clamp_cell[k] >= 0) clamp[clamp_cell[k] / 64][clamp_cell[k] % 64] = 1'b1;
        end
      end
      if (clamp_now) begin
        for (k = 0; k < NW; k = k + 1) issue(OP_CLAMP, k, clamp[k]);
      end
      for (k = 0; k < NW; k = k + 1) inj[k] = 64'd0;
      for (k = 0; k < n_pairs; k = k + 1) begin
        if (pair_step[k] == i) inj[pair_cell[k] / 64][pair_cell[k] % 64] = 1'b1;
      end
      for (k = 0; k < NW; k = k + 1) begin
        if (inj[k] != 64'd0) issue(OP_INJECT, k, inj[k]);
      end
      issue(OP_SIGNAL, 0, 64'd0);
      trace_step;
    end
    flush;
    if (trace_fd != 0) $fclose(trace_fd);
    if (!$value$plusargs("dump=%s", path)) $fatal(1, "codi_tb: +dump=FILE missing");
    fd = $fopen(path, "w");
    dump_state(fd);
    $fclose(fd);
    $finish;
  end
endmodule

`resetall
