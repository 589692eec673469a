# OPENR::New/Set/DeleteCdtVectorData and the camera's table state; the test
# reads the internal state header (src/camera/cdt_state.h) on purpose.
aibo_add_test(NAME cdt_api_test SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/cdt_api_test.cpp
              LIBS aibo::openr aibo::camera)
target_include_directories(cdt_api_test PRIVATE ${CMAKE_SOURCE_DIR}/openr_emu/src)
