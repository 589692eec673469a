aibo_add_test(NAME ant_test SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/ant_test.cpp LIBS aibo::antmcoop)
