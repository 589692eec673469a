# OPENR::ControlPrimitive's camera requests; reads the settings it sets.
aibo_add_test(NAME camera_control_test SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/camera_control_test.cpp
              LIBS aibo::openr)
target_include_directories(camera_control_test PRIVATE ${CMAKE_SOURCE_DIR}/openr_emu/src)
