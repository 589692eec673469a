# libantMCOOP.so: the program's side of ANT, the network stack, for robot objects
# that link -lantMCOOP: requests are mCOOP messages to the IPStack object (src/net).
add_library(antMCOOP SHARED ant.cpp)
add_library(aibo::antmcoop ALIAS antMCOOP)
target_include_directories(antMCOOP PUBLIC ${CMAKE_SOURCE_DIR}/openr_emu/include)
target_link_libraries(antMCOOP PUBLIC aibo::openr)
aibo_target_warnings(antMCOOP)
