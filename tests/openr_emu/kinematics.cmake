aibo_add_test(NAME kinematics_test SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/kinematics_test.cpp LIBS aibo::openr)
target_include_directories(kinematics_test PRIVATE ${CMAKE_SOURCE_DIR}/openr_emu/src)
