# aperios_emu: the object runtime. libaperios.so holds the kernel (scheduler,
# messages, virtual time, the mCOOP C API), the loader, the config parsers and
# the runner; one copy per process, shared by the runner and every object.
find_package(ZLIB REQUIRED)

# Config parsers and /MS path mapping: pure code, no kernel state.
add_library(aperios_config OBJECT src/config.cpp src/ms_path.cpp)
target_include_directories(aperios_config PUBLIC include ${CMAKE_SOURCE_DIR}/openr_emu/include)
aibo_target_warnings(aperios_config)

add_library(aperios SHARED
  src/cpu.cpp
  src/kernel.cpp
  src/mcoop.cpp
  src/loader.cpp
  src/elf_hash.cpp
  src/runner.cpp
  src/crash.cpp
  src/emon_log.cpp
  src/float_cast.cpp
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
# Robot code's frame-pointer chain runs on through the kernel's dispatch, so that a stack
# walker of a framework's own (Tekkotsu's) reaches its end instead of garbage (OpenR.cmake).
target_compile_options(aperios PRIVATE -fno-omit-frame-pointer)

add_subdirectory(stubgen)

