# Synthesizes a 4x4x4 machine with Yosys and checks that it maps to gates and flip-flops with
# no latches: about one flip-flop per state bit (20 per cell: type 2, gate 3, sig 1, acc 4,
# gene 8, inject 1, clamp 1) plus the command registers, less what the optimizer proves
# constant.
execute_process(
  COMMAND ${YOSYS} -q -p "read_verilog -I${RTL_DIR} ${RTL_DIR}/codi_machine.v; chparam -set X 4 -set Y 4 -set Z 4 codi_machine; synth -top codi_machine; check -assert; tee -o ${OUT} stat"
  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "yosys failed (${rc}):\n${out}\n${err}")
endif()
file(READ ${OUT} stat)
string(REGEX MATCHALL "\\$_S?DFFE?_[A-Z0-9_]+ +[0-9]+" ffs "${stat}")
set(total 0)
foreach(line ${ffs})
  string(REGEX MATCH "[0-9]+$" n "${line}")
  math(EXPR total "${total} + ${n}")
endforeach()
if(stat MATCHES "DLATCH")
  message(FATAL_ERROR "synthesis inferred latches:\n${stat}")
endif()
# 64 cells x 20 state bits, plus op (3), addr (6), data (64), threshold (3), mode, changed.
math(EXPR expected "64 * 20 + 3 + 6 + 64 + 3 + 1 + 1")
if(total LESS 1152 OR total GREATER expected)
  message(FATAL_ERROR "expected about ${expected} flip-flops, found ${total}:\n${stat}")
endif()
message(STATUS "synthesized: ${total} flip-flops")
