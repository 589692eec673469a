# camera_model: the ERS-210 camera. Scene rendering (OSMesa), the CMOS model's
# effects as pure functions on images, the multiresolution filter and the
# colour detection engine.
add_library(camera_model STATIC)
add_library(aibo::camera ALIAS camera_model)
target_include_directories(camera_model PUBLIC include)
aibo_target_warnings(camera_model)

# --- CMOS model: profiles, line exposure, distortion, vignetting, blur, noise ---
set(CAMERA_CMOS_SOURCES src/cmos.cpp src/cmos_profile.cpp)
target_sources(camera_model PRIVATE ${CAMERA_CMOS_SOURCES})
# The per-pixel loops are written to vectorise; -O3 lets GCC do it.
set_source_files_properties(${CAMERA_CMOS_SOURCES} PROPERTIES COMPILE_OPTIONS "-O3")
target_compile_definitions(camera_model PUBLIC
  AIBO_CAMERA_DATA_DIR="${CMAKE_SOURCE_DIR}/data/camera")
# --- end CMOS model ---
