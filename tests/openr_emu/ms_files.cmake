# The file-call wrappers of libOPENR. The test binary is linked the way mkbin
# links a robot object, with one --wrap per call in aperios::WRAPPED_FILE_CALLS
# (read from the header, so the list lives in one place), so that its plain
# fopen("/MS/...") calls go through the wrappers.
file(STRINGS ${CMAKE_SOURCE_DIR}/aperios_emu/include/aperios/ms_files.h _aibo_wrap_line
     REGEX "WRAPPED_FILE_CALLS = \"[^\"]*\"")
string(REGEX REPLACE ".*WRAPPED_FILE_CALLS = \"([^\"]*)\".*" "\\1" _aibo_wrapped_calls
       "${_aibo_wrap_line}")
if(NOT _aibo_wrapped_calls)
  message(FATAL_ERROR "WRAPPED_FILE_CALLS not found in aperios/ms_files.h")
endif()
string(REPLACE "," ",--wrap=" _aibo_wrap_flags "${_aibo_wrapped_calls}")
aibo_add_test(NAME ms_files_test SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/ms_files_test.cpp
              LIBS aibo::openr)
target_link_options(ms_files_test PRIVATE "-Wl,--wrap=${_aibo_wrap_flags}")
