# stubgen2: turns an object's stub.cfg into def.h, entry.h, <Obj>Stub.h and
# <Obj>Stub.cc. The parser and generator are a library so the tests can drive
# them without the file system; the tool lives in the SDK root next to mkbin,
# where Sony-style robot Makefiles expect it.
add_library(stubgen_core STATIC stubgen.cpp)
target_include_directories(stubgen_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_features(stubgen_core PUBLIC cxx_std_17)
aibo_target_warnings(stubgen_core)

add_executable(stubgen2 main.cpp)
target_link_libraries(stubgen2 PRIVATE stubgen_core aibo_cli)
set_target_properties(stubgen2 PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${AIBO_SDK_ROOT}/OPEN_R/bin)
aibo_target_warnings(stubgen2)
install(TARGETS stubgen2 DESTINATION OPEN_R/bin)
