aibo_add_test(NAME stance_test SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/stance_test.cpp LIBS aibo::openr)
target_include_directories(stance_test PRIVATE ${CMAKE_SOURCE_DIR}/openr_emu/src)
