find_package(benchmark REQUIRED)
# The machines codi-bench and step-counts set up (bench_machines.h).
add_library(codi_bench_machines STATIC bench_machines.cc)
target_link_libraries(codi_bench_machines PUBLIC codi_engine_factory)
codi_set_warnings(codi_bench_machines)

add_executable(codi-bench codi_bench.cc)
target_link_libraries(codi-bench PRIVATE codi_bench_machines benchmark::benchmark)
codi_set_warnings(codi-bench)

add_executable(robot-bench robot_bench.cc)
target_link_libraries(robot-bench PRIVATE codi_robot benchmark::benchmark)
target_compile_definitions(robot-bench PRIVATE CODI_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
codi_set_warnings(robot-bench)

# Built here so that it always compiles; scripts/bench-against.sh also builds it against an
# earlier tree.
add_executable(growth-ab growth_ab.cc)
target_link_libraries(growth-ab PRIVATE codi_engines codi_format benchmark::benchmark)
target_compile_definitions(growth-ab PRIVATE CODI_HAVE_GROW_UNTIL_STABLE)
codi_set_warnings(growth-ab)

# A fixed number of steps inside callgrind's instrumentation (scripts/counts.sh).
add_executable(step-counts step_counts.cc)
target_link_libraries(step-counts PRIVATE codi_bench_machines)
codi_set_warnings(step-counts)
if(CODI_BUILD_TESTS)
  # Its count of cell updates (3x3x3 cells x 2 steps x 64 lanes), and a one-line error with
  # exit status 2 for a bad argument.
  add_test(NAME bench.step_counts.updates COMMAND step-counts size=3 steps=2 lanes=64)
  set_tests_properties(bench.step_counts.updates PROPERTIES
                       PASS_REGULAR_EXPRESSION "^3456 cell updates\n$")
  add_test(NAME bench.step_counts.bad_argument
           COMMAND sh -c "out=$($<TARGET_FILE:step-counts> size=0 2>&1); rc=$?; \
[ $rc -eq 2 ] && [ \"$out\" = 'step-counts: expected size=0 (1..64), found '\\''0'\\''' ]")
endif()
