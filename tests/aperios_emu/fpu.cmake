aibo_add_test(NAME fpu_test SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/fpu_test.cpp LIBS aibo::aperios)
# Compiled as the SDK compiles robot code (OPENR_COMPILE_ONLY_FLAGS, cmake/OpenR.cmake).
if(OPENR_COMPILE_ONLY_FLAGS)
  aibo_add_test(NAME float_cast_test SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/float_cast_test.cpp
                LIBS aibo::aperios)
  target_compile_options(float_cast_test PRIVATE ${OPENR_COMPILE_ONLY_FLAGS})
endif()
