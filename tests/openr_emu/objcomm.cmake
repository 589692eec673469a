aibo_add_test(NAME objcomm_test SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/objcomm_test.cpp LIBS aibo::objectcomm)
