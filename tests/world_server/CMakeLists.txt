# Tests of world_server: the world (field file, Step, clocks, determinism).
aibo_add_test(NAME world_test SOURCES world_test.cpp LIBS aibo::world)
aibo_add_test(NAME world_field_test SOURCES field_test.cpp LIBS aibo::world)
aibo_add_test(NAME world_clock_test SOURCES clock_test.cpp LIBS aibo::world)

# --- Protocol and network -------------------------------------------------------------------
# The codec (round trips, each decode error, a seeded run of the fuzz entry point), the
# server over loopback with the lock-step stand-in host, and the libFuzzer target (clang).
aibo_add_test(NAME world_protocol_test SOURCES protocol_test.cpp codec_fuzz_test.cpp
              LIBS aibo::world_protocol)
aibo_add_test(NAME world_server_test SOURCES server_test.cpp LIBS aibo::world_net)
aibo_add_test(NAME world_host_test SOURCES world_host_test.cpp LIBS aibo::world_host)
aibo_add_test(NAME aibo_world_test SOURCES aibo_world_test.cpp LIBS aibo::world_net)
add_dependencies(aibo_world_test aibo-world)
if(CMAKE_CXX_COMPILER_ID MATCHES Clang)
  # The codec is compiled into the target, not linked, so that libFuzzer sees its coverage.
  add_executable(world_codec_fuzz codec_fuzz.cpp ${CMAKE_SOURCE_DIR}/world_server/src/protocol.cpp
                                  ${CMAKE_SOURCE_DIR}/world_server/src/input_check.cpp)
  target_include_directories(world_codec_fuzz PRIVATE ${CMAKE_SOURCE_DIR}/tests
                                                      ${CMAKE_SOURCE_DIR}/world_server/include)
  target_compile_options(world_codec_fuzz PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_options(world_codec_fuzz PRIVATE -fsanitize=fuzzer,address,undefined)
  set_target_properties(world_codec_fuzz PROPERTIES RUNTIME_OUTPUT_DIRECTORY
                                                    ${CMAKE_BINARY_DIR}/tests)
  aibo_target_warnings(world_codec_fuzz)
endif()
# --- end protocol and network ---------------------------------------------------------------

# --- The match launcher ---------------------------------------------------------------------
# Match and summary files, and aibo-match run with fake world and robot scripts.
aibo_add_test(NAME match_test SOURCES match_test.cpp LIBS aibo::world_match)
add_dependencies(match_test aibo-match)
# --- Web monitor ----------------------------------------------------------------------------
# The monitor over loopback with a fake backend: HTTP routes, WebSocket snapshots and
# commands, slow clients, the recording and its replay, the JSON reader and writer.
aibo_add_test(NAME world_monitor_test SOURCES monitor_test.cpp LIBS aibo::world_monitor)
# --- end web monitor ------------------------------------------------------------------------
