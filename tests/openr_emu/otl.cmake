# The OPEN-R template library's OPair, OQueue and ODeque.
aibo_add_test(NAME otl_test SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/otl_test.cpp LIBS aibo::openr)
