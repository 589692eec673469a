aibo_add_test(NAME effector_test SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/effector_test.cpp
              LIBS aibo::body)
