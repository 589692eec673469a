# The libc file entry points of libaperios. The test binary is linked plainly, as the
# runner is: its own file calls, libstdc++'s and zlib's go through them.
find_package(ZLIB REQUIRED)
aibo_add_test(NAME ms_files_test SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/ms_files_test.cpp
              LIBS aibo::aperios ZLIB::ZLIB)
# libxml2, where the host has it: Tekkotsu's .kin and camera XML files load through it.
find_package(LibXml2 QUIET)
if(LibXml2_FOUND)
  target_link_libraries(ms_files_test PRIVATE LibXml2::LibXml2)
  target_compile_definitions(ms_files_test PRIVATE AIBO_HAVE_LIBXML2=1)
endif()
