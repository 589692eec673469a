aibo_add_test(NAME sensor_frames_test SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/sensor_frames_test.cpp
              LIBS aibo::body)
