# libantMCOOP.so: the program's side of ANT, the network stack, for robot objects
# that link -lantMCOOP: requests are mCOOP messages to the IPStack object (src/net).
# It also holds the address types' members (IPAddress, HWAddress, the IPv4 error
# names), which Sony ships in libInternet.
add_library(antMCOOP SHARED ant.cpp internet.cpp)
add_library(aibo::antmcoop ALIAS antMCOOP)
target_include_directories(antMCOOP PUBLIC ${CMAKE_SOURCE_DIR}/openr_emu/include)
target_link_libraries(antMCOOP PUBLIC aibo::openr)
aibo_target_warnings(antMCOOP)

# libInternet.so: a GNU ld script naming libantMCOOP, so that Sony's Makefiles'
# -lInternet links the address types whether or not they also name -lantMCOOP,
# with one copy of each symbol in the process. -l keeps it relocatable: mkbin
# always passes -L for the SDK root's OPEN_R/lib.
set(AIBO_LIBINTERNET_SCRIPT ${CMAKE_LIBRARY_OUTPUT_DIRECTORY}/libInternet.so
    CACHE INTERNAL "the libInternet link script in the SDK root")
file(WRITE ${AIBO_LIBINTERNET_SCRIPT}
     "/* GNU ld script: Sony's libInternet is part of libantMCOOP here. */\n"
     "INPUT(-lantMCOOP)\n")
