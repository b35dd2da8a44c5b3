# Synthesizes the machine at one size with Yosys (generic `synth`, or `synth_ice40`), writes the
# gate-level netlist with write_verilog, and compiles it with Icarus Verilog into the testbench
# rtl/sim/codi_tb.v (CODI_NETLIST; the iCE40 cells from Yosys' own simulation models), for the
# gate-level lock-step test. Arguments: YOSYS, IVERILOG, RTL_DIR, FLOW (synth|synth_ice40),
# X, Y, Z, OUT (the .vvp to write; the netlist goes beside it).
set(netlist ${OUT}.v)
execute_process(
  COMMAND ${YOSYS} -q -p "read_verilog -I${RTL_DIR} ${RTL_DIR}/codi_machine.v; chparam -set X ${X} -set Y ${Y} -set Z ${Z} codi_machine; ${FLOW} -top codi_machine; write_verilog -noattr ${netlist}.tmp"
  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "yosys ${FLOW} failed (${rc}):\n${out}\n${err}")
endif()
file(RENAME ${netlist}.tmp ${netlist})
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
