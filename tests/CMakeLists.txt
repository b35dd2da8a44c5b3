find_package(GTest REQUIRED)
include(GoogleTest)

# codi_add_test(name sources...): a GoogleTest program whose cases are each a ctest test.
function(codi_add_test name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE codi_host GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE CODI_BIN="$<TARGET_FILE:codi>"
                                             CODI_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  codi_set_warnings(${name})
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
endfunction()

codi_add_test(rule_test rule_test.cc)
codi_add_test(lockstep_test lockstep_test.cc)
codi_add_test(packed_test packed_test.cc)
codi_add_test(robot_test robot_test.cc)
codi_add_test(controller_test controller_test.cc)
codi_add_test(text_format_test text_format_test.cc)
codi_add_test(cli_test cli_test.cc)
add_dependencies(cli_test codi)

add_test(NAME format.clang-format
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/format_check.cmake)
