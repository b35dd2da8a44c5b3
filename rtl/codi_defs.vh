// codi_defs.vh: encodings shared by the CoDi-1Bit RTL, included inside module bodies.
//
// Host commands on op_i. Each is sampled at a rising clock edge and executed at the next one,
// so the host may issue one command per clock.
//   OP_NOP     nothing
//   OP_GENE    write gene byte data[7:0] of cell addr
//   OP_INJECT  set the inject bits of cells 64*addr .. 64*addr+63 to data[63:0] (used and
//              cleared by the next OP_SIGNAL)
//   OP_CONFIG  threshold = data[2:0], dendrite combine = data[3] (0 XOR, 1 OR)
//   OP_LOAD    step 0: every cell's state from its gene; clears the inject and clamp bits
//   OP_GROW    one growth step of the whole array; changed_o tells whether a cell grew
//   OP_SIGNAL  one signaling step of the whole array; clears the inject bits
//   OP_CLAMP   set the clamp bits of cells 64*addr .. 64*addr+63 to data[63:0]; they hold for
//              every following OP_SIGNAL until written again or cleared by OP_LOAD
localparam [2:0] OP_NOP = 3'd0;
localparam [2:0] OP_GENE = 3'd1;
localparam [2:0] OP_INJECT = 3'd2;
localparam [2:0] OP_CONFIG = 3'd3;
localparam [2:0] OP_LOAD = 3'd4;
localparam [2:0] OP_GROW = 3'd5;
localparam [2:0] OP_SIGNAL = 3'd6;
localparam [2:0] OP_CLAMP = 3'd7;
