find_package(benchmark REQUIRED)
add_executable(codi-bench codi_bench.cc)
target_link_libraries(codi-bench PRIVATE codi_host benchmark::benchmark)
codi_set_warnings(codi-bench)
