find_package(benchmark REQUIRED)
add_executable(codi-bench codi_bench.cc)
target_link_libraries(codi-bench PRIVATE codi_engine_factory benchmark::benchmark)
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
