# The ERS-210 primitive table, OPENR::OpenPrimitive/ClosePrimitive and the
# command vectors. The test reads the internal table header on purpose.
aibo_add_test(NAME primitives_test SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/primitives_test.cpp
              LIBS aibo::openr)
target_include_directories(primitives_test PRIVATE ${CMAKE_SOURCE_DIR}/openr_emu/src)
