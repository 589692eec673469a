aibo_add_test(NAME ant_test SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/ant_test.cpp LIBS aibo::antmcoop)
aibo_add_test(NAME ip_stack_test SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/ip_stack_test.cpp
              LIBS aibo::net aibo::antmcoop)
aibo_add_test(NAME tcp_gateway_test SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/tcp_gateway_test.cpp
              LIBS aibo::net)
aibo_add_test(NAME internet_test SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/internet_test.cpp
              LIBS aibo::antmcoop)
aibo_add_test(NAME era201d1_test SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/era201d1_test.cpp
              LIBS aibo::era201d1 aibo::net)
aibo_add_test(NAME ether_layout_test SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/ether_layout_test.cpp
              LIBS aibo::antmcoop)
aibo_add_test(NAME radio_tcp_test SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/radio_tcp_test.cpp
              LIBS aibo::net)
