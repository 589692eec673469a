# stubgen2: parser/generator unit tests, plus end-to-end runs of the built tool
# whose output is compiled with the robot-code flags.
aibo_add_test(NAME stubgen_test SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/stubgen_test.cpp LIBS stubgen_core)
add_dependencies(stubgen_test stubgen2)
target_compile_definitions(stubgen_test PRIVATE STUBGEN2_PATH="$<TARGET_FILE:stubgen2>")
