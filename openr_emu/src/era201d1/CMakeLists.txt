# libERA201D1.so: the wireless LAN card's driver API for robot objects that link
# -lERA201D1; it answers from the WLAN settings the runner publishes in libOPENR
# (src/net/process_net.h).
add_library(ERA201D1 SHARED era201d1.cpp)
add_library(aibo::era201d1 ALIAS ERA201D1)
target_include_directories(ERA201D1 PUBLIC ${CMAKE_SOURCE_DIR}/openr_emu/include
                           PRIVATE ${CMAKE_SOURCE_DIR}/openr_emu/src)
target_link_libraries(ERA201D1 PUBLIC aibo::openr)
aibo_target_warnings(ERA201D1)
