# One camera frame as OFbkImageVectorData (src/camera/fbk_image_vector.h),
# read back through OFbkImage as Sony's samples do.
aibo_add_test(NAME fbk_image_test SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/fbk_image_test.cpp
              LIBS aibo::openr aibo::camera)
target_include_directories(fbk_image_test PRIVATE ${CMAKE_SOURCE_DIR}/openr_emu/src)
