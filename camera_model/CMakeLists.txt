# camera_model: the ERS-210 camera. Scene rendering (OSMesa), the CMOS model's
# effects as pure functions on images, the multiresolution filter and the
# colour detection engine. A static library; each part adds its sources below.
add_library(camera_model STATIC)
add_library(aibo::camera ALIAS camera_model)
target_include_directories(camera_model PUBLIC include)
aibo_target_warnings(camera_model)

# The multiresolution filter (layers H, M, L) and the colour detection engine
# (layer C).
target_sources(camera_model PRIVATE src/multires.cpp src/cdt.cpp)
