# Benchmarks (Google Benchmark). Results, with the machine and date, go in
# BENCHMARKS.md; ./aibo bench runs them.
find_package(benchmark REQUIRED)

openr_add_object(TARGET RtSubject STUB_CFG robots/RtSubject/stub.cfg
                 OCF robots/RtSubject/rtSubject.ocf SOURCES robots/RtSubject/RtSubject.cc
                 INCLUDE_DIRS robots/RtSubject BIN_NAME RTSUBJ.BIN)
openr_add_object(TARGET RtObserver STUB_CFG robots/RtObserver/stub.cfg
                 OCF robots/RtObserver/rtObserver.ocf SOURCES robots/RtObserver/RtObserver.cc
                 INCLUDE_DIRS robots/RtObserver BIN_NAME RTOBS.BIN)
openr_add_memory_stick(TARGET roundtrip_ms DIR roundtrip/MS CONF_DIR robots/MS/OPEN-R/MW/CONF
                       OBJECTS RtSubject RtObserver)

add_executable(roundtrip_bench roundtrip_bench.cpp)
target_link_libraries(roundtrip_bench PRIVATE aibo::aperios aibo::openr aibo::objectcomm
                                              benchmark::benchmark)
target_compile_definitions(roundtrip_bench PRIVATE AIBO_BENCH_DIR="${CMAKE_CURRENT_BINARY_DIR}")
set_target_properties(roundtrip_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bench)
add_dependencies(roundtrip_bench roundtrip_ms)
aibo_target_warnings(roundtrip_bench)

# --- World server (protocol and network) ----------------------------------------------------
add_executable(server_bench server_bench.cpp)
target_link_libraries(server_bench PRIVATE aibo::world_net benchmark::benchmark)
set_target_properties(server_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bench)
aibo_target_warnings(server_bench)
# --- end world server -----------------------------------------------------------------------
