aibo_add_test(NAME power_test SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/power_test.cpp
              LIBS aibo::openr aibo::aperios)
target_include_directories(power_test PRIVATE ${CMAKE_SOURCE_DIR}/openr_emu/src)
