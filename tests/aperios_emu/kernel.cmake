aibo_add_test(NAME kernel_test SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/kernel_test.cpp LIBS aibo::aperios)
