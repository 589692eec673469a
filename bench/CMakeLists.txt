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

# The body's rest on the floor (openr_emu/src/body/stance.h).
add_executable(body_bench body_bench.cpp)
target_link_libraries(body_bench PRIVATE aibo::openr benchmark::benchmark)
target_include_directories(body_bench PRIVATE ${CMAKE_SOURCE_DIR}/openr_emu/src)
set_target_properties(body_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bench)
aibo_target_warnings(body_bench)

# --- Scene and renderer
add_executable(render_bench render_bench.cpp)
target_link_libraries(render_bench PRIVATE aibo::camera benchmark::benchmark)
target_compile_definitions(render_bench PRIVATE AIBO_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
set_target_properties(render_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bench)
aibo_target_warnings(render_bench)
# --- end scene and renderer
# The multiresolution filter and the colour detection engine (camera_model).
add_executable(multires_bench multires_bench.cpp)
target_link_libraries(multires_bench PRIVATE aibo::camera benchmark::benchmark)
set_target_properties(multires_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bench)
aibo_target_warnings(multires_bench)
add_executable(world_bench world_bench.cpp)
target_link_libraries(world_bench PRIVATE aibo::world aibo::world_protocol benchmark::benchmark)
set_target_properties(world_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bench)
aibo_target_warnings(world_bench)
# --- CMOS camera model: stages, whole frames, the OpenCV chain beside them ---
add_executable(camera_bench camera_bench.cpp)
target_link_libraries(camera_bench PRIVATE aibo::camera benchmark::benchmark)
include(AiboOpenCV)
if(AIBO_OPENCV_FOUND)
  target_link_libraries(camera_bench PRIVATE aibo::opencv)
  target_compile_definitions(camera_bench PRIVATE AIBO_BENCH_OPENCV)
else()
  message(STATUS "OpenCV core/imgproc not found: camera_bench without the OpenCV chain")
endif()
set_target_properties(camera_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bench)
aibo_target_warnings(camera_bench)

add_executable(cmos_tradeoff cmos_tradeoff.cpp)
target_link_libraries(cmos_tradeoff PRIVATE aibo::camera aibo::cli)
set_target_properties(cmos_tradeoff PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bench)
aibo_target_warnings(cmos_tradeoff)
# --- end CMOS camera model ---
# --- Whole camera frames with the real renderer, and the speed-vs-accuracy study ---
add_executable(frame_bench frame_bench.cpp)
target_link_libraries(frame_bench PRIVATE aibo::camera benchmark::benchmark)
target_compile_definitions(frame_bench PRIVATE AIBO_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
if(AIBO_OPENCV_FOUND)
  target_link_libraries(frame_bench PRIVATE aibo::opencv)
  target_compile_definitions(frame_bench PRIVATE AIBO_BENCH_OPENCV)
endif()
set_target_properties(frame_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bench)
aibo_target_warnings(frame_bench)
add_executable(camera_tradeoff camera_tradeoff.cpp)
target_link_libraries(camera_tradeoff PRIVATE aibo::camera aibo::cli)
target_compile_definitions(camera_tradeoff PRIVATE AIBO_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
set_target_properties(camera_tradeoff PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bench)
aibo_target_warnings(camera_tradeoff)
# --- end whole camera frames ---
# --- World server (protocol and network) ----------------------------------------------------
add_executable(server_bench server_bench.cpp)
target_link_libraries(server_bench PRIVATE aibo::world_net benchmark::benchmark)
set_target_properties(server_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bench)
aibo_target_warnings(server_bench)
# --- end world server -----------------------------------------------------------------------

# The network: a robot that floods its subnet with broadcasts, and one that streams TCP to
# another over the radio (bench/net_speed.sh).
openr_add_object(TARGET RadioFlood STUB_CFG robots/RadioFlood/stub.cfg
                 OCF robots/RadioFlood/radioFlood.ocf SOURCES robots/RadioFlood/RadioFlood.cc
                 INCLUDE_DIRS robots/RadioFlood LIBS antMCOOP BIN_NAME RADIOFLD.BIN)
openr_add_memory_stick(TARGET RadioFlood_ms DIR RadioFlood/MS
                       CONF_DIR robots/RadioFlood/MS/OPEN-R/MW/CONF OBJECTS RadioFlood)
openr_add_object(TARGET TcpStream STUB_CFG robots/TcpStream/stub.cfg
                 OCF robots/TcpStream/tcpStream.ocf SOURCES robots/TcpStream/TcpStream.cc
                 INCLUDE_DIRS robots/TcpStream LIBS antMCOOP BIN_NAME TCPSTRM.BIN)
openr_add_memory_stick(TARGET TcpStream_ms DIR TcpStream/MS
                       CONF_DIR robots/TcpStream/MS/OPEN-R/MW/CONF OBJECTS TcpStream)

# The monitor's JSON: snapshots written and read back (world_monitor, nlohmann/json).
add_executable(monitor_bench monitor_bench.cpp)
target_link_libraries(monitor_bench PRIVATE aibo::world_monitor benchmark::benchmark)
set_target_properties(monitor_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bench)
aibo_target_warnings(monitor_bench)

# The calibration of the CPU model's factors (docs/cpu.md): colour segmentation
# of a layer-H image, against Tekkotsu's profile of the same work on the robot.
add_executable(segment_bench segment_bench.cpp)
target_link_libraries(segment_bench PRIVATE aibo::camera benchmark::benchmark)
set_target_properties(segment_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bench)
aibo_target_warnings(segment_bench)
