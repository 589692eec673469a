# The libc file entry points of libaperios. The test binary is linked plainly, as the
# runner is: its own file calls, libstdc++'s and zlib's go through them.
find_package(ZLIB REQUIRED)
aibo_add_test(NAME ms_files_test SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/ms_files_test.cpp
              LIBS aibo::aperios ZLIB::ZLIB)
