aibo_add_test(NAME joints_test SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/joints_test.cpp LIBS aibo::openr)
target_include_directories(joints_test PRIVATE ${CMAKE_SOURCE_DIR}/openr_emu/src)
