# camera_model: the ERS-210 camera. Scene rendering (OSMesa), the CMOS model's
# effects as pure functions on images, the multiresolution filter and the
# colour detection engine.
add_library(camera_model INTERFACE)
add_library(aibo::camera ALIAS camera_model)
target_include_directories(camera_model INTERFACE include)
