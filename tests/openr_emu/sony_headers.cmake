# Sony's header graph: every header name of Sony's SDK exists in the SDK root and makes
# visible what Sony's made visible (the list in sony_headers.txt), compiled with the root's
# mipsel-linux-g++.
aibo_add_test(NAME sony_headers_test SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/sony_headers_test.cpp)
target_compile_definitions(sony_headers_test PRIVATE
  SONY_HEADERS_LIST="${CMAKE_CURRENT_SOURCE_DIR}/sony_headers.txt")
add_dependencies(sony_headers_test sdk)
