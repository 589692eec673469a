# The SDK root in ${AIBO_SDK_ROOT}, laid out like Sony's OPEN_R_SDK so that a team's
# Makefiles work with only OPENRSDK_ROOT changed:
#
#   bin/mipsel-linux-{gcc,g++,c++,cpp,ld,as,ar,nm,ranlib,strip,objcopy,objdump,...}
#                       wrappers over the host toolchain
#   OPEN_R/include/     the SDK headers (copied from openr_emu/include)
#   OPEN_R/lib/         libaperios.so, libOPENR.so, libObjectComm.so, libantMCOOP.so,
#                       libERA201D1.so (built there directly), libInternet.so (a link script)
#   OPEN_R/bin/         mkbin, stubgen2, gzcp
#   cmake/OpenR.cmake   openr_add_object() for teams using CMake
#
# Every script finds the root from its own location, so the tree can be moved or installed
# (`cmake --install build --prefix DIR` gives the same layout). `cmake --build build
# --target sdk` makes a complete root.

include(${aibo_emu_SOURCE_DIR}/cmake/OpenR.cmake)  # the flag lists

set(include_src ${CMAKE_CURRENT_SOURCE_DIR}/../include)
get_filename_component(include_src ${include_src} ABSOLUTE)
set(include_dst ${AIBO_SDK_ROOT}/OPEN_R/include)
set(stage ${CMAKE_CURRENT_BINARY_DIR}/stage)

# --- Headers: one copy command per file, so an edit re-copies just that header. ---------
file(GLOB_RECURSE headers LIST_DIRECTORIES false CONFIGURE_DEPENDS RELATIVE ${include_src}
     ${include_src}/*)
set(header_outputs)
foreach(rel IN LISTS headers)
  add_custom_command(OUTPUT ${include_dst}/${rel}
                     COMMAND ${CMAKE_COMMAND} -E copy ${include_src}/${rel} ${include_dst}/${rel}
                     DEPENDS ${include_src}/${rel}
                     VERBATIM)
  list(APPEND header_outputs ${include_dst}/${rel})
endforeach()
# A header removed from the source must not linger in the root.
file(GLOB_RECURSE copied LIST_DIRECTORIES false RELATIVE ${include_dst} ${include_dst}/*)
foreach(rel IN LISTS copied)
  if(NOT rel IN_LIST headers)
    file(REMOVE ${include_dst}/${rel})
  endif()
endforeach()
add_custom_target(sdk_headers ALL
  COMMAND ${CMAKE_COMMAND} -E make_directory ${include_dst}/OPENR ${include_dst}/R4000
  DEPENDS ${header_outputs}
  COMMENT "SDK headers in ${include_dst}"
  VERBATIM)

# --- Tool wrappers and mkbin: configured into ${stage}, copied into the root. ------------
function(_sdk_sh_words out_var)
  foreach(word IN LISTS ARGN)
    if(word MATCHES "[ \t\"'\\$`]")
      message(FATAL_ERROR "OpenR.cmake: flag '${word}' needs quoting; keep flags to plain words")
    endif()
  endforeach()
  list(JOIN ARGN " " words)
  set(${out_var} "${words}" PARENT_SCOPE)
endfunction()

set(OPENR_INCLUDES_SH)
foreach(sub IN LISTS OPENR_INCLUDE_SUBDIRS)
  string(APPEND OPENR_INCLUDES_SH " -I\"$root/${sub}\"")
endforeach()
string(STRIP "${OPENR_INCLUDES_SH}" OPENR_INCLUDES_SH)

_sdk_sh_words(OPENR_COMPILE_ONLY_FLAGS_SH ${OPENR_COMPILE_ONLY_FLAGS})

set(tool_files)
set(tool_outputs)
# _sdk_tool(name template host host_var flag_list_var): one wrapper.
function(_sdk_tool name template host host_var flags_var)
  if(NOT host)
    message(WARNING "SDK root: no host program for mipsel-linux-${name}; left out")
    return()
  endif()
  set(OPENR_TOOL mipsel-linux-${name})
  set(OPENR_HOST ${host})
  get_filename_component(OPENR_HOST_NAME ${host} NAME)
  set(OPENR_HOST_VAR ${host_var})
  if(flags_var)
    _sdk_sh_words(OPENR_FLAGS_SH ${${flags_var}})
  endif()
  configure_file(${CMAKE_CURRENT_SOURCE_DIR}/${template} ${stage}/bin/${OPENR_TOOL} @ONLY
                 FILE_PERMISSIONS OWNER_READ OWNER_WRITE OWNER_EXECUTE GROUP_READ
                                  GROUP_EXECUTE WORLD_READ WORLD_EXECUTE)
  set(tool_files ${tool_files} ${stage}/bin/${OPENR_TOOL} PARENT_SCOPE)
endfunction()

find_program(OPENR_HOST_CPP NAMES cpp)
find_program(OPENR_HOST_AS NAMES as)
find_program(OPENR_HOST_SIZE NAMES size)
find_program(OPENR_HOST_STRINGS NAMES strings)
find_program(OPENR_HOST_CXXFILT NAMES c++filt)
foreach(tool READELF ADDR2LINE OBJCOPY OBJDUMP)
  if(NOT CMAKE_${tool})
    string(TOLOWER ${tool} lower)
    find_program(CMAKE_${tool} NAMES ${lower})
  endif()
endforeach()

_sdk_tool(gcc mipsel-linux-compiler.in "${CMAKE_C_COMPILER}" CC OPENR_C_FLAGS)
_sdk_tool(g++ mipsel-linux-compiler.in "${CMAKE_CXX_COMPILER}" CXX OPENR_CXX_FLAGS)
_sdk_tool(c++ mipsel-linux-compiler.in "${CMAKE_CXX_COMPILER}" CXX OPENR_CXX_FLAGS)
_sdk_tool(cpp mipsel-linux-compiler.in "${OPENR_HOST_CPP}" CPP OPENR_CPP_FLAGS)
_sdk_tool(ld mipsel-linux-tool.in "${CMAKE_LINKER}" "" "")
_sdk_tool(as mipsel-linux-tool.in "${OPENR_HOST_AS}" "" "")
_sdk_tool(ar mipsel-linux-tool.in "${CMAKE_AR}" "" "")
_sdk_tool(nm mipsel-linux-tool.in "${CMAKE_NM}" "" "")
_sdk_tool(ranlib mipsel-linux-tool.in "${CMAKE_RANLIB}" "" "")
_sdk_tool(strip mipsel-linux-tool.in "${CMAKE_STRIP}" "" "")
_sdk_tool(objcopy mipsel-linux-tool.in "${CMAKE_OBJCOPY}" "" "")
_sdk_tool(objdump mipsel-linux-tool.in "${CMAKE_OBJDUMP}" "" "")
_sdk_tool(readelf mipsel-linux-tool.in "${CMAKE_READELF}" "" "")
_sdk_tool(addr2line mipsel-linux-tool.in "${CMAKE_ADDR2LINE}" "" "")
_sdk_tool(size mipsel-linux-tool.in "${OPENR_HOST_SIZE}" "" "")
_sdk_tool(strings mipsel-linux-tool.in "${OPENR_HOST_STRINGS}" "" "")
_sdk_tool(c++filt mipsel-linux-tool.in "${OPENR_HOST_CXXFILT}" "" "")

set(OPENR_HOST_CC ${CMAKE_C_COMPILER})
set(OPENR_HOST_CXX ${CMAKE_CXX_COMPILER})
_sdk_sh_words(OPENR_LINK_FLAGS_SH ${OPENR_LINK_FLAGS})
_sdk_sh_words(OPENR_DEFAULT_LIBS_SH ${OPENR_DEFAULT_LIBS})
_sdk_sh_words(OPENR_SONY_ONLY_LIBS_SH ${OPENR_SONY_ONLY_LIBS})
configure_file(mkbin.in ${stage}/OPEN_R/bin/mkbin @ONLY
               FILE_PERMISSIONS OWNER_READ OWNER_WRITE OWNER_EXECUTE GROUP_READ GROUP_EXECUTE
                                WORLD_READ WORLD_EXECUTE)
# OpenR.cmake checks .ocf files with this copy at configure time, before the root exists.
set(OPENR_MKBIN_STAGED ${stage}/OPEN_R/bin/mkbin CACHE INTERNAL "mkbin, as configured")

file(COPY ${CMAKE_CURRENT_SOURCE_DIR}/gzcp DESTINATION ${stage}/OPEN_R/bin)

foreach(file IN LISTS tool_files ITEMS ${stage}/OPEN_R/bin/mkbin ${stage}/OPEN_R/bin/gzcp)
  file(RELATIVE_PATH rel ${stage} ${file})
  add_custom_command(OUTPUT ${AIBO_SDK_ROOT}/${rel}
                     COMMAND ${CMAKE_COMMAND} -E copy ${file} ${AIBO_SDK_ROOT}/${rel}
                     DEPENDS ${file}
                     VERBATIM)
  list(APPEND tool_outputs ${AIBO_SDK_ROOT}/${rel})
endforeach()
add_custom_command(OUTPUT ${AIBO_SDK_ROOT}/cmake/OpenR.cmake
                   COMMAND ${CMAKE_COMMAND} -E copy ${aibo_emu_SOURCE_DIR}/cmake/OpenR.cmake
                           ${AIBO_SDK_ROOT}/cmake/OpenR.cmake
                   DEPENDS ${aibo_emu_SOURCE_DIR}/cmake/OpenR.cmake
                   VERBATIM)
add_custom_target(sdk_tools ALL
  DEPENDS ${tool_outputs} ${AIBO_SDK_ROOT}/cmake/OpenR.cmake
  COMMENT "SDK tools in ${AIBO_SDK_ROOT}")

# --- The system memory-stick trees teams copy (OPEN_R/MS_ERS200). -------------------------
include(${CMAKE_CURRENT_SOURCE_DIR}/system_trees.cmake)

# --- The whole root. ----------------------------------------------------------------------
add_custom_target(sdk ALL COMMENT "SDK root ${AIBO_SDK_ROOT}")
add_dependencies(sdk sdk_headers sdk_tools)
foreach(target aperios OPENR ObjectComm antMCOOP ERA201D1 stubgen2)
  if(TARGET ${target})
    add_dependencies(sdk ${target})
  else()
    message(WARNING "SDK root: no target ${target} yet; the root will lack it")
  endif()
endforeach()

# --- install: the same layout under the prefix. -------------------------------------------
install(DIRECTORY ${include_src}/ DESTINATION OPEN_R/include)
install(DIRECTORY DESTINATION OPEN_R/include/R4000)
install(PROGRAMS ${tool_files} DESTINATION bin)
install(PROGRAMS ${stage}/OPEN_R/bin/mkbin ${stage}/OPEN_R/bin/gzcp DESTINATION OPEN_R/bin)
install(FILES ${aibo_emu_SOURCE_DIR}/cmake/OpenR.cmake DESTINATION cmake)
foreach(lib aperios OPENR ObjectComm antMCOOP ERA201D1)
  if(TARGET ${lib})
    # They find each other next to themselves once installed.
    set_target_properties(${lib} PROPERTIES INSTALL_RPATH "$ORIGIN")
    install(TARGETS ${lib} LIBRARY DESTINATION OPEN_R/lib)
  endif()
endforeach()
if(AIBO_LIBINTERNET_SCRIPT)
  install(FILES ${AIBO_LIBINTERNET_SCRIPT} DESTINATION OPEN_R/lib)
endif()
# stubgen2 installs itself into OPEN_R/bin (aperios_emu/stubgen).
if(TARGET aibo-robot)
  install(TARGETS aibo-robot RUNTIME DESTINATION bin)
endif()
