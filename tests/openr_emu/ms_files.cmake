# The file-call wrappers of libOPENR. The test binary is linked the way mkbin
# links a robot object (OPENR_LINK_FLAGS from cmake/OpenR.cmake: one --wrap per
# wrapped call), so that its plain fopen("/MS/...") calls go through them.
aibo_add_test(NAME ms_files_test SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/ms_files_test.cpp
              LIBS aibo::openr)
target_link_options(ms_files_test PRIVATE ${OPENR_LINK_FLAGS})
