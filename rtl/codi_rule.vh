// codi_rule.vh: the cell rule's decodes and bit-sliced adder parts, as functions over the 64
// cells of a word (bit j of a result is cell j's answer), included inside codi_tile's module.

  ////////////////////////////////////////////
  // The cell rule's decodes, written once  //
  ////////////////////////////////////////////
  // Each works on the 64 cells of a word at once: bit j of the result is cell j's answer.
  // Type t1:t0: 0 BLANK, 1 NEURON, 2 AXON, 3 DENDRITE.
  function [63:0] neuron_of(input [63:0] t1, input [63:0] t0);
    neuron_of = ~t1 & t0;
  endfunction
  function [63:0] axon_of(input [63:0] t1, input [63:0] t0);
    axon_of = t1 & ~t0;
  endfunction
  function [63:0] dend_of(input [63:0] t1, input [63:0] t0);
    dend_of = t1 & t0;
  endfunction
  function [63:0] blank_of(input [63:0] t1, input [63:0] t0);
    blank_of = ~t1 & ~t0;
  endfunction
  // The axis of a gate g2:g1:g0 (gate d points toward direction d: x 0/1, y 2/3, z 4/5), and
  // gate d itself (one-hot).
  function [63:0] axis_x(input [63:0] g2, input [63:0] g1);
    axis_x = ~g2 & ~g1;
  endfunction
  function [63:0] gate_is(input [63:0] g2, input [63:0] g1, input [63:0] g0, input integer d);
    gate_is = ((d & 4) != 0 ? g2 : ~g2) & ((d & 2) != 0 ? g1 : ~g1) & ((d & 1) != 0 ? g0 : ~g0);
  endfunction
  // What a word's cells receive from one direction: the sent plane's words lo and hi (the
  // words holding the neighbours of the word's cells) shifted by the offset's bit part r.
  function [63:0] receive(input [63:0] lo, input [63:0] hi, input integer r);
    receive = (lo >> r) | (hi << (64 - r));
  endfunction
  // Bit-sliced adder parts: sum and carry of three planes.
  function [63:0] xor3(input [63:0] p, input [63:0] q, input [63:0] r);
    xor3 = p ^ q ^ r;
  endfunction
  function [63:0] maj3(input [63:0] p, input [63:0] q, input [63:0] r);
    maj3 = (p & q) | (r & (p ^ q));
  endfunction
  // Bit-sliced population count of six planes of which at most four are set, as
  // {ones, twos, fours}: two full adders, a half adder joining their sums and a full adder
  // joining their carries.
  function [191:0] count6(input [63:0] p0, input [63:0] p1, input [63:0] p2,
                          input [63:0] p3, input [63:0] p4, input [63:0] p5);
    reg [63:0] sa, ca, sb, cb, h;
    begin
      sa = xor3(p0, p1, p2);
      ca = maj3(p0, p1, p2);
      sb = xor3(p3, p4, p5);
      cb = maj3(p3, p4, p5);
      h = sa & sb;
      count6 = {sa ^ sb, xor3(ca, cb, h), maj3(ca, cb, h)};
    end
  endfunction

