# Tests of camera_model: image effects on synthetic images, the renderer, the filters.
aibo_add_test(NAME cmos_test SOURCES cmos_test.cpp LIBS aibo::camera)
aibo_add_test(NAME cmos_profile_test SOURCES cmos_profile_test.cpp LIBS aibo::camera)
