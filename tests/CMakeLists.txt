find_package(GTest REQUIRED)
include(GoogleTest)

# The test programs are assertions and set-up around the libraries' code, which keeps its own
# optimization: GCC compiles them at -O1 in 60 % of the time -O3 takes (cli_test.cc 4.9 s
# against 8.2 s, GCC 12), a third of the tests' build time.
add_compile_options($<$<AND:$<CXX_COMPILER_ID:GNU>,$<CONFIG:Release>>:-O1>)

# codi_add_test(name [SLOW] LIBS libraries... SOURCES sources...): a GoogleTest program, linked
# with only the libraries it tests, whose cases are each a ctest test, labelled "unit" (every
# case a few seconds at most, `ctest -L unit` well under two minutes) unless SLOW.
function(codi_add_test name)
  cmake_parse_arguments(arg "SLOW" "" "LIBS;SOURCES" ${ARGN})
  add_executable(${name} ${arg_SOURCES})
  target_link_libraries(${name} PRIVATE ${arg_LIBS} GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE CODI_BIN="$<TARGET_FILE:codi>"
                                             CODI_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  if(CODI_SANITIZE)
    target_compile_definitions(${name} PRIVATE CODI_SANITIZED=1)
  endif()
  codi_set_warnings(${name})
  if(arg_SLOW)
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
  else()
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS unit)
  endif()
endfunction()

codi_add_test(layout_test LIBS codi_common SOURCES layout_test.cc)
codi_add_test(tokenizer_test LIBS codi_common SOURCES tokenizer_test.cc)
codi_add_test(files_test LIBS codi_common SOURCES files_test.cc)
codi_add_test(process_counters_test LIBS codi_common SOURCES process_counters_test.cc)
codi_add_test(text_format_test LIBS codi_format SOURCES text_format_test.cc)
codi_add_test(rule_test LIBS codi_engine_factory SOURCES rule_test.cc)
codi_add_test(lockstep_test LIBS codi_engine_factory SOURCES lockstep_test.cc)
codi_add_test(packed_test SLOW LIBS codi_engine_factory SOURCES packed_test.cc)
codi_add_test(packed_threads_test SLOW LIBS codi_engine_factory SOURCES packed_threads_test.cc)
codi_add_test(worker_pool_test LIBS codi_engines SOURCES worker_pool_test.cc)
codi_add_test(packed_lanes_test LIBS codi_engines SOURCES packed_lanes_test.cc)
# Every one-cell input of both signaling logics at every threshold: pure vector logic, no memory
# access for a sanitizer to check (the kernels' loads and stores run under them in packed_test),
# and the sanitizer builds' slowest compile (41 s with UBSan), so it is left out of them.
if(NOT CODI_SANITIZE)
  codi_add_test(signal_logic_test LIBS codi_engines SOURCES signal_logic_test.cc)
endif()
codi_add_test(robot_test LIBS codi_robot SOURCES robot_test.cc)
codi_add_test(random_world_test LIBS codi_robot SOURCES random_world_test.cc)
codi_add_test(controller_test LIBS codi_ga SOURCES controller_test.cc)
codi_add_test(evolution_test LIBS codi_ga SOURCES evolution_test.cc)
codi_add_test(islands_test LIBS codi_ga SOURCES islands_test.cc)
codi_add_test(regress_test LIBS codi_regress SOURCES regress_test.cc)
add_dependencies(regress_test codi)
codi_add_test(episode_threads_test LIBS codi_ga SOURCES episode_threads_test.cc)
codi_add_test(evolve_files_test LIBS codi_ga SOURCES evolve_files_test.cc)
codi_add_test(golden_test LIBS codi_ga SOURCES golden_test.cc)
codi_add_test(network_test LIBS codi_analysis codi_engine_factory SOURCES network_test.cc)
codi_add_test(cli_test LIBS codi_format SOURCES cli_test.cc)
add_dependencies(cli_test codi)
codi_add_test(cli_evolve_test LIBS codi_format nlohmann_json::nlohmann_json SOURCES cli_evolve_test.cc)
add_dependencies(cli_evolve_test codi)
codi_add_test(reliability_test LIBS codi_common SOURCES reliability_test.cc)
add_dependencies(reliability_test codi)
codi_add_test(command_files_test LIBS codi_common SOURCES command_files_test.cc)
add_dependencies(command_files_test codi)

# The RTL under Icarus Verilog, against the reference engine.
find_program(CODI_IVERILOG_BIN iverilog REQUIRED)
find_program(CODI_VVP_BIN vvp REQUIRED)
codi_add_test(icarus_test SLOW LIBS codi_engine_factory codi_regress SOURCES icarus_test.cc)
target_compile_definitions(icarus_test PRIVATE CODI_VVP="${CODI_VVP_BIN}")

# The gate-level netlists, compiled into the testbench, as fixtures: Yosys synth and
# synth_ice40 of a 5x5x5 machine (two words per plane; one tile, flat netlists). gate_test runs
# the Icarus cases on them; scripts/gates.sh builds the netlists of one-word tiles, kept
# hierarchical, at other sizes and runs every case of both flows on them (scripts/long-checks.sh
# at 8x8x8). The sanitizer builds leave them out: their C++ is icarus_test's, which they run.
if(NOT CODI_SANITIZE)
  set(gates_dir ${CMAKE_CURRENT_BINARY_DIR}/gates)
  file(MAKE_DIRECTORY ${gates_dir})
  add_executable(gate_test icarus_test.cc)
  target_link_libraries(gate_test PRIVATE codi_engine_factory GTest::gtest_main)
  target_compile_definitions(gate_test PRIVATE CODI_GATE_LEVEL CODI_GATES_DIR="${gates_dir}"
                                               CODI_VVP="${CODI_VVP_BIN}")
  codi_set_warnings(gate_test)
  foreach(case synth:5x5x5:0 synth_ice40:5x5x5:0)
    string(REPLACE ":" ";" parts ${case})
    list(GET parts 0 flow)
    list(GET parts 1 size)
    list(GET parts 2 tile_words)
    string(REPLACE "x" ";" dims ${size})
    list(GET dims 0 sx)
    list(GET dims 1 sy)
    list(GET dims 2 sz)
    add_test(NAME rtl.gates.${flow}.${size}
      COMMAND ${CMAKE_COMMAND} -DYOSYS=${YOSYS_BIN} -DIVERILOG=${CODI_IVERILOG_BIN}
              -DRTL_DIR=${CODI_RTL_DIR} -DFLOW=${flow} -DX=${sx} -DY=${sy} -DZ=${sz}
              -DTILE_WORDS=${tile_words} -DOUT=${gates_dir}/${flow}_${size}.vvp
              -P ${CODI_RTL_DIR}/gate_netlist.cmake)
    set_tests_properties(rtl.gates.${flow}.${size} PROPERTIES FIXTURES_SETUP gates_${flow}_${size})
    # Each netlist's cases wait only for it.
    if(flow STREQUAL "synth")
      set(prefix Gates)
    else()
      set(prefix Ice40)
    endif()
    gtest_discover_tests(gate_test DISCOVERY_TIMEOUT 60 TEST_FILTER "*/${prefix}${size}*"
                         TEST_LIST gate_tests_${flow}_${size}
                         PROPERTIES FIXTURES_REQUIRED gates_${flow}_${size})
  endforeach()
endif()

add_subdirectory(fuzz)

add_test(NAME format.clang-format
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/format_check.cmake)
set_tests_properties(format.clang-format PROPERTIES LABELS unit)

# The SystemC platform: the register interface and the machine behind it (platform_test runs
# its cases inside the simulation: its own sc_main, not gtest_main), and codi-sc against
# codi replay.
add_executable(platform_test platform_test.cc)
target_link_libraries(platform_test PRIVATE codi_platform codi_engine_factory GTest::gtest)
codi_set_warnings(platform_test)
gtest_discover_tests(platform_test DISCOVERY_TIMEOUT 60 PROPERTIES LABELS unit)
codi_add_test(platform_episode_test LIBS codi_format SOURCES platform_episode_test.cc)
target_compile_definitions(platform_episode_test PRIVATE CODI_SC_BIN="$<TARGET_FILE:codi-sc>")
add_dependencies(platform_episode_test codi codi-sc)

# The ranks of a build without MPI: ranks.cc compiled again, alone.
codi_add_test(ranks_test LIBS codi_common
              SOURCES ranks_test.cc ${PROJECT_SOURCE_DIR}/host/mpi/ranks.cc)

# codi over MPI ranks (mpirun -np 1, 2 and 3), with an MPI to run them.
if(MPI_CXX_FOUND)
  codi_add_test(mpi_test LIBS codi_common nlohmann_json::nlohmann_json SOURCES mpi_test.cc)
  target_compile_definitions(mpi_test PRIVATE CODI_MPIRUN="${MPIEXEC_EXECUTABLE}")
  add_dependencies(mpi_test codi)
endif()
