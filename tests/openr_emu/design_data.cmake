# OPENR::FindDesignData on stick files, plain and gzipped.
find_package(ZLIB REQUIRED)
aibo_add_test(NAME design_data_test SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/design_data_test.cpp
              LIBS aibo::openr ZLIB::ZLIB)
