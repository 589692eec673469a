aibo_add_test(NAME touch_test SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/touch_test.cpp LIBS aibo::openr)
target_include_directories(touch_test PRIVATE ${CMAKE_SOURCE_DIR}/openr_emu/src)
