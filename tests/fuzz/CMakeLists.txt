# Fuzzing every parser that reads a file: the seeded run under GoogleTest (any compiler), and
# the libFuzzer target (clang builds). The world's socket protocol has its own target
# (tests/world_server, world_codec_fuzz).
set(AIBO_PARSER_LIBS aibo::world world_match world_monitor aibo::world_protocol aperios_config
                     aibo::camera stubgen_core)
aibo_add_test(NAME parsers_fuzz_test SOURCES parsers_fuzz_test.cpp LIBS ${AIBO_PARSER_LIBS})
if(CMAKE_CXX_COMPILER_ID MATCHES Clang)
  # Linked, not compiled in: for coverage-guided runs configure the whole build with
  # -DCMAKE_CXX_FLAGS=-fsanitize=fuzzer-no-link so that the parsers' libraries are instrumented,
  # or compile the parsers in, as the run in world_server/README.md did.
  add_executable(parsers_fuzz parsers_fuzz.cpp)
  target_include_directories(parsers_fuzz PRIVATE ${CMAKE_SOURCE_DIR}/tests)
  target_link_libraries(parsers_fuzz PRIVATE ${AIBO_PARSER_LIBS})
  target_compile_options(parsers_fuzz PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_options(parsers_fuzz PRIVATE -fsanitize=fuzzer,address,undefined)
  set_target_properties(parsers_fuzz PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
  aibo_target_warnings(parsers_fuzz)
endif()
