aibo_add_test(NAME syslog_test SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/syslog_test.cpp
              ${CMAKE_CURRENT_SOURCE_DIR}/syslog_debug_on.cpp LIBS aibo::openr)
