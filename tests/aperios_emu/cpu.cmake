aibo_add_test(NAME cpu_test SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/cpu_test.cpp LIBS aibo::aperios)
