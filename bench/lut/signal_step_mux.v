// One cell's signaling step (spec 6 and 7) as plain arithmetic on the mux logic's record
// (sim/packed_layout.h): for each direction d the bit sig ? pass : inhibit, which is the signal
// for an excitatory (or plain) input, its complement for an inhibitory one, 0 for none and 1
// for a neuron's constant input, and the bias bit worth 2, so that a neuron's inputs plus twice
// its bias sum to its excitatory minus its inhibitory inputs that fire, plus 4. For counting what
// a logic synthesizer maps it to (scripts/signal-luts.sh), beside signal_step.v. Inject and
// clamp are left out: the kernels apply them after the step. Not part of the machine's RTL.
`default_nettype none

module signal_step_mux #(
    parameter integer T  = 2,  // threshold, 0..6
    parameter integer OR = 0   // 1: a DENDRITE takes the OR of its inputs, 0: their XOR
) (
    input  wire [5:0] sig,      // neighbour d fires
    input  wire [5:0] pass,     // the bit taken when neighbour d fires
    input  wire [5:0] inhibit,  // the bit taken when it does not
    input  wire       bias,     // a NEURON's bias, worth 2
    input  wire       neuron,
    input  wire [3:0] acc,      // the counter, two's complement
    output wire       out,
    output wire [3:0] acc_next
);
  `include "count6.vh"
  localparam signed [5:0] Threshold = T[5:0];
  wire [5:0] b = (sig & pass) | (~sig & inhibit);
  wire signed [5:0] s = $signed({{2{acc[3]}}, acc}) + $signed({3'b000, count6(b)}) +
      $signed({4'b0000, bias, 1'b0}) - 6'sd4;
  wire fire = s > Threshold;
  wire sat = s < -6'sd8;
  wire comb = OR != 0 ? |b : ^b;
  assign out = neuron ? fire : comb;
  assign acc_next = (!neuron || fire) ? 4'd0 : (sat ? 4'b1000 : s[3:0]);
endmodule
