aibo_add_test(NAME image_sensor_test SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/image_sensor_test.cpp
              LIBS aibo::body)
