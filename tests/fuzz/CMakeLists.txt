# The fuzz targets (one per input the program reads), the regression test that replays
# tests/regressions/ and the seeds through them, and, with CODI_FUZZ (clang), one libFuzzer
# harness per target with a short ctest run each (label "fuzz"); scripts/fuzz.sh runs them for
# longer.
add_library(codi_fuzz_targets STATIC fuzz_targets.cc)
target_link_libraries(codi_fuzz_targets PUBLIC codi_cli)
codi_set_warnings(codi_fuzz_targets)

codi_add_test(regression_test LIBS codi_fuzz_targets SOURCES regression_test.cc)

if(CODI_FUZZ)
  set(CODI_FUZZ_SECONDS 5 CACHE STRING "Seconds each fuzz harness runs in ctest")
  set(targets genome:FuzzGenome state:FuzzState inject:FuzzInject clamp:FuzzClamp world:FuzzWorld
      params:FuzzParams checkpoint:FuzzCheckpoint sweep:FuzzSweep cli:FuzzCli)
  foreach(pair ${targets})
    string(REPLACE ":" ";" parts ${pair})
    list(GET parts 0 name)
    list(GET parts 1 fn)
    add_executable(fuzz_${name} fuzz_main.cc)
    target_compile_definitions(fuzz_${name} PRIVATE CODI_FUZZ_TARGET=${fn})
    target_link_libraries(fuzz_${name} PRIVATE codi_fuzz_targets)
    target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
    codi_set_warnings(fuzz_${name})
    set(corpus ${CMAKE_CURRENT_BINARY_DIR}/corpus/${name})
    file(MAKE_DIRECTORY ${corpus})
    set(seeds ${CMAKE_CURRENT_SOURCE_DIR}/seeds/${name})
    if(name STREQUAL "world")
      list(APPEND seeds ${PROJECT_SOURCE_DIR}/worlds)
    endif()
    if(EXISTS ${PROJECT_SOURCE_DIR}/tests/regressions/${name})
      list(APPEND seeds ${PROJECT_SOURCE_DIR}/tests/regressions/${name})
    endif()
    add_test(NAME fuzz.${name}
      COMMAND fuzz_${name} -max_total_time=${CODI_FUZZ_SECONDS} -timeout=10 -rss_limit_mb=2048
              -print_final_stats=1 ${corpus} ${seeds})
    set_tests_properties(fuzz.${name} PROPERTIES LABELS fuzz)
  endforeach()
endif()
