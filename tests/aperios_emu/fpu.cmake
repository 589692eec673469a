aibo_add_test(NAME fpu_test SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/fpu_test.cpp LIBS aibo::aperios)
