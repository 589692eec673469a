aibo_add_test(NAME body_state_test SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/body_state_test.cpp
              LIBS aibo::openr)
target_include_directories(body_state_test PRIVATE ${CMAKE_SOURCE_DIR}/openr_emu/src)
