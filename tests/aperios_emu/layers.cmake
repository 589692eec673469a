aibo_add_test(NAME layers_test SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/layers_test.cpp)
