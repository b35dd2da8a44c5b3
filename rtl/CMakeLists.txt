# The RTL: lint at several sizes as tests (the Yosys syntheses are tests/CMakeLists.txt's
# gate-level fixtures and the FPGA flow check).
set(CODI_RTL_SOURCES ${CODI_RTL_DIR}/codi_machine.v ${CODI_RTL_DIR}/codi_tile.v PARENT_SCOPE)

if(CODI_BUILD_TESTS)
  find_program(VERILATOR_BIN verilator REQUIRED)
  find_program(YOSYS_BIN yosys REQUIRED)
  foreach(size 1x1x1 5x5x5 7x3x5 24x24x24 64x2x3 64x64x64)
    string(REPLACE "x" ";" dims ${size})
    list(GET dims 0 sx)
    list(GET dims 1 sy)
    list(GET dims 2 sz)
    add_test(NAME rtl.lint.${size}
      COMMAND ${VERILATOR_BIN} --lint-only -F ${CODI_RTL_DIR}/codi.vc
              -GX=${sx} -GY=${sy} -GZ=${sz} ${CODI_RTL_DIR}/codi_machine.v
              ${CODI_RTL_DIR}/codi_tile.v)
  endforeach()
  # The largest size takes a minute of Verilator's time: a long check (scripts/long-checks.sh),
  # outside the test command, which runs ctest -LE long.
  set_tests_properties(rtl.lint.64x64x64 PROPERTIES LABELS long)
  # The machine as one-word tiles (the form of the gate-level netlists) and as tiles of three
  # words (a last tile shorter than the others).
  foreach(case 5x5x5:1 8x8x8:1 7x3x5:3 64x2x3:1)
    string(REPLACE ":" ";" parts ${case})
    list(GET parts 0 size)
    list(GET parts 1 tile_words)
    string(REPLACE "x" ";" dims ${size})
    list(GET dims 0 sx)
    list(GET dims 1 sy)
    list(GET dims 2 sz)
    add_test(NAME rtl.lint.tiles${tile_words}.${size}
      COMMAND ${VERILATOR_BIN} --lint-only -F ${CODI_RTL_DIR}/codi.vc
              -GX=${sx} -GY=${sy} -GZ=${sz} -GTileWords=${tile_words}
              ${CODI_RTL_DIR}/codi_machine.v ${CODI_RTL_DIR}/codi_tile.v)
  endforeach()
  # Out-of-range parameters must stop elaboration.
  add_test(NAME rtl.lint.rejects-bad-size
    COMMAND ${VERILATOR_BIN} --lint-only -F ${CODI_RTL_DIR}/codi.vc -GX=65
            ${CODI_RTL_DIR}/codi_machine.v ${CODI_RTL_DIR}/codi_tile.v)
  set_tests_properties(rtl.lint.rejects-bad-size PROPERTIES WILL_FAIL TRUE)
  # The FPGA flow at a small size (synth_ice40, nextpnr-ice40 for an HX8K, icepack), so that it
  # cannot rot; scripts/fpga.sh runs the whole study.
  add_test(NAME rtl.fpga.2x2x2
    COMMAND bash ${PROJECT_SOURCE_DIR}/scripts/fpga.sh --check 2x2x2
            --out ${CMAKE_CURRENT_BINARY_DIR}/fpga-check)
endif()
