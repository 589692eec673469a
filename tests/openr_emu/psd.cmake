aibo_add_test(NAME psd_test SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/psd_test.cpp LIBS aibo::openr)
target_include_directories(psd_test PRIVATE ${CMAKE_SOURCE_DIR}/openr_emu/src)
