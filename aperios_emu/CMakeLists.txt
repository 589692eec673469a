# aperios_emu: the object runtime. libaperios.so holds the kernel (scheduler,
# messages, virtual time, the mCOOP C API), the loader, the config parsers and
# the runner; one copy per process, shared by the runner and every object.
find_package(ZLIB REQUIRED)

# Config parsers and /MS path mapping: pure code, no kernel state.
add_library(aperios_config OBJECT src/config.cpp src/ms_path.cpp)
target_include_directories(aperios_config PUBLIC include ${CMAKE_SOURCE_DIR}/openr_emu/include)
aibo_target_warnings(aperios_config)

add_library(aperios SHARED
  src/kernel.cpp
  src/mcoop.cpp
  src/loader.cpp
  src/elf_hash.cpp
  src/runner.cpp
  src/crash.cpp
  src/emon_log.cpp
  src/fpu.cpp
  src/watchdog.cpp
  src/ms_files.c
  src/low_memory.cpp
  src/ms_files.cpp
  $<TARGET_OBJECTS:aperios_config>)
add_library(aibo::aperios ALIAS aperios)
target_include_directories(aperios PUBLIC include ${CMAKE_SOURCE_DIR}/openr_emu/include)
target_link_libraries(aperios PUBLIC ${CMAKE_DL_LIBS} PRIVATE ZLIB::ZLIB)
aibo_target_warnings(aperios)

add_subdirectory(stubgen)

add_executable(aibo-robot app/aibo_robot.cpp app/world_link.cpp)
target_link_libraries(aibo-robot PRIVATE aibo::aperios aibo::openr aibo::objectcomm aibo::body aibo::net
                                         aibo::openr_camera world_host)
target_compile_definitions(aibo-robot PRIVATE AIBO_DATA_DIR="${CMAKE_SOURCE_DIR}/data")
aibo_target_warnings(aibo-robot)
# Linked at a fixed low address, so that its heap lies below 4 GiB (src/low_memory.cpp).
set_target_properties(aibo-robot PROPERTIES POSITION_INDEPENDENT_CODE OFF)
target_link_options(aibo-robot PRIVATE -no-pie)
