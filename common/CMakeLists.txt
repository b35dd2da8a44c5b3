# codi_common: what every part shares and that knows nothing of CoDi: the seeded generator,
# the tokenizer of the text files, reading inputs and writing results atomically, counting
# events over a region of a program (the benchmarks' hardware counters).
add_library(codi_common STATIC files.cc printf.cc process_counters.cc progress.cc tokenizer.cc)
target_include_directories(codi_common PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(codi_common PUBLIC fmt::fmt nlohmann_json::nlohmann_json)
codi_set_warnings(codi_common)
