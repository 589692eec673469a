# Tests of camera_model: image effects on synthetic images, the renderer, the filters.

# --- Scene and renderer
aibo_add_test(NAME scene_test SOURCES scene_test.cpp LIBS aibo::camera)
aibo_add_test(NAME render_test SOURCES render_test.cpp LIBS aibo::camera)
# --- end scene and renderer
