# Fails when any C++ file of the project differs from clang-format's output.
find_program(CLANG_FORMAT clang-format REQUIRED)
file(GLOB_RECURSE files ${SOURCE_DIR}/sim/*.cc ${SOURCE_DIR}/sim/*.h ${SOURCE_DIR}/host/*.cc
     ${SOURCE_DIR}/host/*.h ${SOURCE_DIR}/tests/*.cc ${SOURCE_DIR}/bench/*.cc
     ${SOURCE_DIR}/robot/*.cc ${SOURCE_DIR}/robot/*.h ${SOURCE_DIR}/tests/*.h
     ${SOURCE_DIR}/platform/*.cc ${SOURCE_DIR}/platform/*.h ${SOURCE_DIR}/common/*.cc
     ${SOURCE_DIR}/common/*.h ${SOURCE_DIR}/format/*.cc ${SOURCE_DIR}/format/*.h
     ${SOURCE_DIR}/analysis/*.cc ${SOURCE_DIR}/analysis/*.h)
execute_process(COMMAND ${CLANG_FORMAT} --dry-run -Werror ${files} RESULT_VARIABLE rc
                ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "clang-format differences:\n${err}")
endif()
