include(${CMAKE_CURRENT_SOURCE_DIR}/config.cmake OPTIONAL)
include(${CMAKE_CURRENT_SOURCE_DIR}/stubgen.cmake OPTIONAL)
include(${CMAKE_CURRENT_SOURCE_DIR}/kernel.cmake OPTIONAL)
include(${CMAKE_CURRENT_SOURCE_DIR}/ms_files.cmake OPTIONAL)
