# camera_model: the ERS-210 camera. Scene rendering (OSMesa), the CMOS model's
# effects as pure functions on images, the multiresolution filter and the
# colour detection engine. A static library; each part adds its sources below.
add_library(camera_model STATIC)
add_library(aibo::camera ALIAS camera_model)
target_include_directories(camera_model PUBLIC include)
aibo_target_warnings(camera_model)

# --- Scene and renderer: the field and scenario files, the ERS-210 figure,
# OSMesa offscreen rendering, PNG output.
find_package(PkgConfig REQUIRED)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
find_package(glm CONFIG REQUIRED)
find_package(ZLIB REQUIRED)
target_sources(camera_model PRIVATE src/pose.cpp src/png.cpp src/image_file.cpp src/renderer.cpp src/robot.cpp
                                    src/scene.cpp)
target_link_libraries(camera_model PRIVATE PkgConfig::OSMESA glm::glm ZLIB::ZLIB)
# The field's shapes come from the one field description, the world's (world/field.h).
target_link_libraries(camera_model PUBLIC aibo::world)

add_executable(aibo-camera app/aibo_camera.cpp)
target_link_libraries(aibo-camera PRIVATE camera_model aibo::cli)
aibo_target_warnings(aibo-camera)
# --- end scene and renderer
# The multiresolution filter (layers H, M, L) and the colour detection engine
# (layer C).
target_sources(camera_model PRIVATE src/multires.cpp src/cdt.cpp src/cdt_file.cpp src/panel.cpp)
# Colour class maps (a real robot's calibration), the colour check and the material fit.
target_sources(camera_model PRIVATE src/colour_check.cpp)
add_executable(aibo-colour app/aibo_colour.cpp)
target_link_libraries(aibo-colour PRIVATE camera_model aibo::cli)
aibo_target_warnings(aibo-colour)
# --- CMOS model: profiles, line exposure, distortion, vignetting, blur, noise ---
set(CAMERA_CMOS_SOURCES src/cmos.cpp src/cmos_profile.cpp)
target_sources(camera_model PRIVATE ${CAMERA_CMOS_SOURCES})
# The per-pixel loops are written to vectorise; -O3 lets GCC do it.
set_source_files_properties(${CAMERA_CMOS_SOURCES} PROPERTIES COMPILE_OPTIONS "-O3")
target_compile_definitions(camera_model PUBLIC
  AIBO_CAMERA_DATA_DIR="${CMAKE_SOURCE_DIR}/data/camera")
# --- end CMOS model ---
