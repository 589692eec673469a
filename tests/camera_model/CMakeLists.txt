# Tests of camera_model: image effects on synthetic images, the renderer, the filters.

# The multiresolution filter and the colour detection engine.
aibo_add_test(NAME multires_test SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/multires_test.cpp
              LIBS aibo::camera)
aibo_add_test(NAME cdt_test SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/cdt_test.cpp LIBS aibo::camera)
