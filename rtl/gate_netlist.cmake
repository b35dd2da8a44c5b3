# Synthesizes the machine at one size with Yosys (generic `synth`, or `synth_ice40`), writes the
# gate-level netlist with write_verilog, and compiles it with Icarus Verilog into the testbench
# rtl/sim/codi_tb.v (CODI_NETLIST; the iCE40 cells from Yosys' own simulation models), for the
# gate-level lock-step test. TILE_WORDS 0 makes one tile and a flat netlist. Built of one-word
# tiles (TILE_WORDS 1, the default), the netlist keeps the machine's hierarchy: a few distinct
# tile modules, each synthesized once, and Icarus compiles small modules quickly (a flat 8x8x8
# netlist took 196 s of generic synthesis and 172 s to compile, the tiled one 22 s and 16 s;
# Icarus looks a net up among all the nets of its module, so one large module compiles in time
# quadratic in its size). Every net of a tiled netlist is then split into single bits, the
# tiles' ports too: Icarus passes a change of one bit of a vector to every reader of the
# vector, and with the tiles' halo and edge ports as vectors of up to 1,536 bits a 5x5x5 case
# ran for 205 s instead of 3 s (a flat netlist is left as it is: split, its one module would
# hold many more nets). Arguments: YOSYS, IVERILOG, RTL_DIR, FLOW (synth|synth_ice40), X, Y, Z,
# TILE_WORDS, OUT (the .vvp to write; the netlist goes beside it).
if(NOT DEFINED TILE_WORDS)
  set(TILE_WORDS 1)
endif()
set(netlist ${OUT}.v)
set(flow_args "")
if(TILE_WORDS EQUAL 0 AND FLOW STREQUAL "synth")
  set(flow_args "-flatten")
elseif(NOT TILE_WORDS EQUAL 0 AND FLOW STREQUAL "synth_ice40")
  set(flow_args "-noflatten")  # synth_ice40 flattens unless told not to
endif()
set(split "")
if(NOT TILE_WORDS EQUAL 0)
  set(split "splitnets; splitnets -ports A:top %n;")
endif()
execute_process(
  COMMAND ${YOSYS} -q -p "read_verilog -I${RTL_DIR} ${RTL_DIR}/codi_machine.v ${RTL_DIR}/codi_tile.v; chparam -set X ${X} -set Y ${Y} -set Z ${Z} -set TileWords ${TILE_WORDS} codi_machine; ${FLOW} ${flow_args} -top codi_machine; check -assert; tee -q -o ${OUT}.stat stat; rename -top codi_machine; ${split} write_verilog -noattr ${netlist}.tmp"
  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "yosys ${FLOW} failed (${rc}):\n${out}\n${err}")
endif()
file(RENAME ${netlist}.tmp ${netlist})
# No latches, and about one flip-flop per state bit: 20 per cell (type 2, gate 3, sig 1, acc 4,
# gene 8, inject 1, clamp 1; at most, for every cell of every word, since the genes and inject
# bits of the cells past the grid's end in the last word are registers too), the readout
# pipeline (10 per word, 10 per group of 64 words, 10 out, 12 + 6 address bits, 2 flags) and
# the command registers (op 3, addr, data 64, threshold 3, mode, changed), less what the
# optimizer proves constant.
# The counts are the whole design's: the statistics' "design hierarchy" part.
file(READ ${OUT}.stat stat)
string(FIND "${stat}" "=== design hierarchy ===" at)
if(at GREATER -1)
  string(SUBSTRING "${stat}" ${at} -1 stat)
endif()
if(stat MATCHES "DLATCH|SB_LATCH|\\$_DLATCH")
  message(FATAL_ERROR "synthesis inferred latches:\n${stat}")
endif()
if(FLOW STREQUAL "synth")
  string(REGEX MATCHALL "\\$_S?DFFC?E?_[A-Z0-9_]+ +[0-9]+" ffs "${stat}")
  set(total 0)
  foreach(line ${ffs})
    string(REGEX MATCH "[0-9]+$" n "${line}")
    math(EXPR total "${total} + ${n}")
  endforeach()
  math(EXPR n "${X} * ${Y} * ${Z}")
  math(EXPR words "(${n} + 63) / 64")
  math(EXPR groups "(${words} + 63) / 64")
  set(addr_w 1)
  math(EXPR reach "1 << ${addr_w}")
  while(reach LESS n)
    math(EXPR addr_w "${addr_w} + 1")
    math(EXPR reach "1 << ${addr_w}")
  endwhile()
  math(EXPR expected "${words} * 64 * 20 + 10 * ${words} + 10 * ${groups} + 10 + 12 + 6 + 2 + 3 + ${addr_w} + 64 + 3 + 1 + 1")
  math(EXPR least "${n} * 18")
  if(total LESS least OR total GREATER expected)
    message(FATAL_ERROR "expected at most ${expected} flip-flops (at least ${least}), found ${total}:\n${stat}")
  endif()
  message(STATUS "${X}x${Y}x${Z}: ${total} flip-flops (at most ${expected})")
endif()
set(cells "")
if(FLOW STREQUAL "synth_ice40")
  execute_process(COMMAND ${YOSYS}-config --datdir OUTPUT_VARIABLE datdir
                  OUTPUT_STRIP_TRAILING_WHITESPACE RESULT_VARIABLE rc2)
  if(NOT rc2 EQUAL 0 OR NOT EXISTS ${datdir}/ice40/cells_sim.v)
    set(datdir /usr/share/yosys)
  endif()
  set(cells ${datdir}/ice40/cells_sim.v)
endif()
execute_process(
  COMMAND ${IVERILOG} -g2012 -DCODI_NETLIST -DNO_ICE40_DEFAULT_ASSIGNMENTS -I${RTL_DIR}
          -Pcodi_tb.X=${X} -Pcodi_tb.Y=${Y} -Pcodi_tb.Z=${Z} -s codi_tb -o ${OUT}.tmp
          ${RTL_DIR}/sim/codi_tb.v ${netlist} ${cells}
  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "iverilog failed on the ${FLOW} netlist (${rc}):\n${out}\n${err}")
endif()
file(RENAME ${OUT}.tmp ${OUT})
message(STATUS "${FLOW} ${X}x${Y}x${Z}: ${OUT}")
