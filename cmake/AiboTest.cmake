# aibo_add_test(NAME name SOURCES a.cpp ... LIBS lib ...): one GoogleTest binary,
# registered with CTest test by test.
include(GoogleTest)
function(aibo_add_test)
  cmake_parse_arguments(T "" "NAME" "SOURCES;LIBS" ${ARGN})
  add_executable(${T_NAME} ${T_SOURCES})
  target_link_libraries(${T_NAME} PRIVATE ${T_LIBS} GTest::gtest GTest::gtest_main)
  target_include_directories(${T_NAME} PRIVATE ${CMAKE_SOURCE_DIR}/tests)
  target_compile_definitions(${T_NAME} PRIVATE
    AIBO_SOURCE_DIR="${CMAKE_SOURCE_DIR}" AIBO_BINARY_DIR="${CMAKE_BINARY_DIR}"
    AIBO_SDK_ROOT="${AIBO_SDK_ROOT}" AIBO_BIN_DIR="${AIBO_BIN_DIR}")
  set_target_properties(${T_NAME} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
  aibo_target_warnings(${T_NAME})
  gtest_discover_tests(${T_NAME} WORKING_DIRECTORY ${CMAKE_BINARY_DIR} DISCOVERY_TIMEOUT 60)
endfunction()
