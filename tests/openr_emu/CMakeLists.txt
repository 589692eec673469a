include(${CMAKE_CURRENT_SOURCE_DIR}/api.cmake OPTIONAL)
include(${CMAKE_CURRENT_SOURCE_DIR}/objcomm.cmake OPTIONAL)
include(${CMAKE_CURRENT_SOURCE_DIR}/ms_files.cmake OPTIONAL)
include(${CMAKE_CURRENT_SOURCE_DIR}/syslog.cmake)
