aibo_add_test(NAME camera_pose_test SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/camera_pose_test.cpp
              LIBS aibo::openr)
target_include_directories(camera_pose_test PRIVATE ${CMAKE_SOURCE_DIR}/openr_emu/src)
