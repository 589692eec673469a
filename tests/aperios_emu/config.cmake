# The memory-stick config parsers and the /MS path mapping.
aibo_add_test(NAME config_test
  SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/config_test.cpp ${CMAKE_CURRENT_SOURCE_DIR}/ms_path_test.cpp
  LIBS aperios_config)
