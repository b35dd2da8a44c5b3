// One cell's signaling step (spec 6 and 7) as plain arithmetic on its inputs, for counting what
// a logic synthesizer maps it to (scripts/signal-luts.sh): the inputs a grown cell's record and
// its neighbours give the packed kernels, the next signal and counter they compute. Inject and
// clamp are left out: the kernels apply them after the step. Not part of the machine's RTL.
`default_nettype none

module signal_step #(
    parameter integer T  = 2,  // threshold, 0..6
    parameter integer OR = 0   // 1: a DENDRITE takes the OR of its inputs, 0: their XOR
) (
    input  wire [5:0] sig,      // neighbour d fires
    input  wire [5:0] pass,     // taken from d (as excitatory in a NEURON)
    input  wire [5:0] inhibit,  // a NEURON's inhibitory input from d
    input  wire       neuron,
    input  wire [3:0] acc,      // the counter, two's complement
    output wire       out,
    output wire [3:0] acc_next
);
  `include "count6.vh"
  localparam signed [5:0] Threshold = T[5:0];
  wire [5:0] e = sig & pass;
  wire [5:0] i = sig & inhibit;
  wire signed [5:0] s = $signed({{2{acc[3]}}, acc}) + $signed({3'b000, count6(e)}) -
      $signed({3'b000, count6(i)});
  wire fire = s > Threshold;
  wire sat = s < -6'sd8;
  wire comb = OR != 0 ? |e : ^e;
  assign out = neuron ? fire : comb;
  assign acc_next = (!neuron || fire) ? 4'd0 : (sat ? 4'b1000 : s[3:0]);
endmodule
