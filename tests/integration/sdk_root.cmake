# The SDK root: layout, mkbin and the compiler wrappers, run against the whole root.
aibo_add_test(NAME sdk_root_test SOURCES ${CMAKE_CURRENT_LIST_DIR}/sdk_root_test.cpp
              LIBS ${CMAKE_DL_LIBS})
add_dependencies(sdk_root_test sdk)
# The strict compiler the old-code snippet is checked against.
target_compile_definitions(sdk_root_test PRIVATE AIBO_HOST_CXX="${CMAKE_CXX_COMPILER}")
