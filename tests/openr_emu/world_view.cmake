aibo_add_test(NAME world_view_test SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/world_view_test.cpp
              LIBS aibo::openr_camera aibo::openr)
target_include_directories(world_view_test PRIVATE ${CMAKE_SOURCE_DIR}/openr_emu/src)
