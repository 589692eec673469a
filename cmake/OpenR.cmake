# OpenR.cmake: build OPEN-R objects and memory-stick trees against the emulator's SDK.
#
# The robot-code flag lists below are the only copy: the SDK root's mipsel-linux-* wrappers
# and mkbin are configured from them, and openr_add_object() compiles and links with them,
# so a robot object comes out the same whether a Sony-style Makefile or CMake built it.
#
# Inside this repository the top-level CMakeLists.txt does include(OpenR); the tools and
# libraries are this build's own targets (stubgen2, aperios, OPENR, ObjectComm) and the SDK
# root is ${AIBO_SDK_ROOT}.
#
# In a team's own project, point at an SDK root (an installed one, `cmake --install build
# --prefix DIR`, or this build's build/sdk) and include this file from it:
#
#   cmake_minimum_required(VERSION 3.20)
#   project(MyRobot C CXX)
#   set(OPENRSDK_ROOT /path/to/sdk)   # or the OPENRSDK_ROOT environment variable
#   include(${OPENRSDK_ROOT}/cmake/OpenR.cmake)
#   openr_add_object(TARGET MyObject STUB_CFG MyObject/stub.cfg OCF MyObject/myObject.ocf
#                    SOURCES MyObject/MyObject.cc BIN_NAME MYOBJ.BIN)
#   openr_add_memory_stick(TARGET ms DIR MS CONF_DIR MS/OPEN-R/MW/CONF OBJECTS MyObject)
#
# Then stubgen2 is ${OPENRSDK_ROOT}/OPEN_R/bin/stubgen2 and the libraries are linked from
# ${OPENRSDK_ROOT}/OPEN_R/lib. Without OPENRSDK_ROOT the root is the folder above this file.
#
# openr_add_object(TARGET name [STUB_CFG stub.cfg] OCF x.ocf SOURCES a.cc ...
#                  [BIN_NAME NAME.BIN] [LIBS lib ...] [DEFINES D=1 ...] [INCLUDE_DIRS dir ...])
#   Runs stubgen2 -o <binary dir>/<name>_stub on stub.cfg (again whenever it changes) and
#   builds <binary dir>/<name>.bin from SOURCES plus the generated <Object>Stub.cc. Without
#   STUB_CFG the sources must bring their own stub (Sony's HelloWorld has a hand-written
#   one). The .ocf is checked at configure time; its object name is linked in as the symbol
#   aibo_ocf_name. BIN_NAME (default: the upper-cased target name cut to 8 characters, plus
#   .BIN) is the file name on the memory stick. LIBS come before the default libraries, as a
#   Makefile's -l flags do on mkbin's command line; Sony-only libraries this SDK lacks
#   (libapsys, ...) are left out with a notice, as mkbin does. INCLUDE_DIRS come before
#   the SDK's include folders, like a Makefile's -I. Options a caller adds afterwards with
#   target_compile_options(name PRIVATE ...) follow the SDK's, so e.g. a -std there wins.
#
# openr_add_memory_stick(TARGET name DIR outdir CONF_DIR dir OBJECTS t1 t2 ... [DATA_DIR dir])
#   Assembles outdir/OPEN-R/MW/{CONF,OBJS,DATA} at build time: the files of CONF_DIR go to
#   CONF, each object's .bin is gzipped into OBJS/<BIN_NAME>, and DATA_DIR's tree (if given)
#   is copied into DATA. A relative DIR is under the current binary dir; relative CONF_DIR
#   and DATA_DIR are under the current source dir.
#
# This file is included more than once in this repository (the SDK folder needs the flag
# lists before the top level includes it), so it only sets variables and defines functions.

if(CMAKE_VERSION VERSION_LESS 3.20)
  message(FATAL_ERROR "OpenR.cmake needs CMake 3.20 or newer (this is ${CMAKE_VERSION})")
endif()

# ---------------------------------------------------------------------------------------
# Where the SDK is.

if(DEFINED aibo_emu_SOURCE_DIR AND CMAKE_CURRENT_LIST_DIR STREQUAL "${aibo_emu_SOURCE_DIR}/cmake")
  set(OPENR_IN_TREE TRUE)
  set(OPENR_SDK_ROOT "${AIBO_SDK_ROOT}")
else()
  set(OPENR_IN_TREE FALSE)
  if(NOT OPENRSDK_ROOT AND DEFINED ENV{OPENRSDK_ROOT})
    set(OPENRSDK_ROOT "$ENV{OPENRSDK_ROOT}")
  endif()
  if(NOT OPENRSDK_ROOT)
    get_filename_component(OPENRSDK_ROOT "${CMAKE_CURRENT_LIST_DIR}/.." ABSOLUTE)
  endif()
  get_filename_component(OPENR_SDK_ROOT "${OPENRSDK_ROOT}" ABSOLUTE)
  if(NOT EXISTS "${OPENR_SDK_ROOT}/OPEN_R/include/OPENR/OObject.h")
    message(FATAL_ERROR "OpenR.cmake: ${OPENR_SDK_ROOT} is not an OPEN-R SDK root "
                        "(no OPEN_R/include/OPENR/OObject.h); set OPENRSDK_ROOT")
  endif()
endif()

set(OPENR_STUBGEN2 "${OPENR_SDK_ROOT}/OPEN_R/bin/stubgen2")
set(OPENR_LIB_DIR "${OPENR_SDK_ROOT}/OPEN_R/lib")

# ---------------------------------------------------------------------------------------
# The flag lists for robot code. Warnings never become errors here.

# Both languages:
#   -fPIC                  every object is a shared object dlopen()ed by the runner.
#   -fsigned-char          char is signed on the AIBO's MIPS, as on x86 but not on ARM hosts.
#   -fno-strict-aliasing   gcc 3.3-era code type-puns freely (*(int*) tags, raw buffers).
#   -fwrapv                and expects signed overflow to wrap.
#   -U_FORTIFY_SOURCE      the robot's libc had no fortified calls (open() as __open_2()).
#   -D__OPENR_EMU__        lets code tell the emulator from the robot.
#   -fno-builtin-strcmp, -fno-builtin-strncmp, -fno-builtin-memcmp
#                          g++ 12 folds strcmp(objectName, "MainObj") at compile time when
#                          objectName is stubgen's const char* const; the era's compiler did
#                          not, and Tekkotsu renames the object in the linked BIN afterwards.
#   -fno-omit-frame-pointer  frameworks walk their own stacks (Tekkotsu's StackTrace follows
#                          the frame pointers on x86); the runtime keeps them too (its CMake).
set(OPENR_COMMON_FLAGS -fPIC -fsigned-char -fno-strict-aliasing -fwrapv -U_FORTIFY_SOURCE
                       -D__OPENR_EMU__ -fno-builtin-strcmp -fno-builtin-strncmp
                       -fno-builtin-memcmp -fno-omit-frame-pointer)
# C++, as g++ 3.3 took it: C++98 with GNU extensions; -fpermissive turns what g++ 3.3
# accepted (unqualified calls into dependent bases, void* to int casts, a member named like
# its type) into warnings; narrowing in aggregate initialisers is C++11's rule, not 3.3's.
set(OPENR_CXX_FLAGS -std=gnu++98 -fpermissive -Wno-narrowing -Wno-write-strings
                    -Wno-deprecated ${OPENR_COMMON_FLAGS})
# C, as gcc 3.3 took it: gnu89 (also for its inline semantics).
set(OPENR_C_FLAGS -std=gnu89 ${OPENR_COMMON_FLAGS})
# The bare preprocessor.
set(OPENR_CPP_FLAGS -U_FORTIFY_SOURCE -D__OPENR_EMU__)

# Flags only some host compilers know. -fno-gnu-unique: on the robot every object had its
# own address space; STB_GNU_UNIQUE symbols (statics of inline functions, template statics)
# would be shared across all loaded objects and would stop them from being unloaded.
include(CheckCXXCompilerFlag)
include(CheckCCompilerFlag)
get_property(_openr_languages GLOBAL PROPERTY ENABLED_LANGUAGES)
if(CXX IN_LIST _openr_languages)
  check_cxx_compiler_flag(-fno-gnu-unique OPENR_HAVE_CXX_NO_GNU_UNIQUE)
  if(OPENR_HAVE_CXX_NO_GNU_UNIQUE)
    list(APPEND OPENR_CXX_FLAGS -fno-gnu-unique)
  endif()
endif()
# Robot code's float to integer conversions are checked as the robot's FPU checks them
# (aperios/fpu.h): the check calls the emulator's own handlers (libaperios), so these flags go
# only where code is compiled, and no sanitizer runtime is linked.
set(OPENR_COMPILE_ONLY_FLAGS)
if(CXX IN_LIST _openr_languages)
  check_cxx_compiler_flag(-fsanitize=float-cast-overflow OPENR_HAVE_FLOAT_CAST_CHECK)
  if(OPENR_HAVE_FLOAT_CAST_CHECK)
    list(APPEND OPENR_COMPILE_ONLY_FLAGS -fsanitize=float-cast-overflow)
  else()
    message(STATUS "OpenR: the host compiler has no -fsanitize=float-cast-overflow; robot code's "
                   "conversions out of range will not trap as on the robot")
  endif()
endif()
if(C IN_LIST _openr_languages)
  # GCC 14 made int-conversion and incompatible-pointer-types errors in C; -fpermissive
  # (C++-only before GCC 14) turns them back into warnings.
  check_c_compiler_flag(-fpermissive OPENR_HAVE_C_PERMISSIVE)
  if(OPENR_HAVE_C_PERMISSIVE)
    list(APPEND OPENR_C_FLAGS -fpermissive)
  endif()
endif()

# Include folders, relative to the SDK root, put after the caller's own -I. OPEN_R/include/gcc33
# holds what the era's toolchain gave that the host's does not: g++ 3.3's backward headers
# (iostream.h, vector.h, ...), an <iostream> that brings <cstdlib>, <cstdio>, <cstring> and
# <cmath> along as g++ 3.3's did, newlib's stricmp family in <string.h>, <sys/syslimits.h>.
set(OPENR_INCLUDE_SUBDIRS OPEN_R/include/R4000 OPEN_R/include OPEN_R/include/gcc33)

# Linking. /MS/... paths need nothing here: libaperios defines the libc file calls for the
# whole process (aperios_emu/src/ms_files.c), so the object's calls, libstdc++'s and every
# other library's reach the memory-stick tree alike.
set(OPENR_LINK_FLAGS -Wl,--no-undefined)
# Always linked after the caller's libraries (mkbin: unless --nodefaultlib).
set(OPENR_DEFAULT_LIBS OPENR aperios stdc++ m)
# What every Sony sample Makefile passes to mkbin; openr_add_object links them by default.
set(OPENR_OBJECT_LIBS ObjectComm OPENR)
# Libraries of Sony's SDK that this SDK does not provide (yet): skipped with a notice when
# they are not found, so that Makefiles naming them still link.
set(OPENR_SONY_ONLY_LIBS apsys OFSpub mcoopstub)

# ---------------------------------------------------------------------------------------
# Helpers.

# _openr_mkbin(out_var): the mkbin script to run at configure time.
function(_openr_mkbin out_var)
  if(OPENR_IN_TREE)
    set(${out_var} "${OPENR_MKBIN_STAGED}" PARENT_SCOPE)
  else()
    set(${out_var} "${OPENR_SDK_ROOT}/OPEN_R/bin/mkbin" PARENT_SCOPE)
  endif()
endfunction()

# openr_ocf_name(ocf out_var): checks an .ocf with mkbin's own checker and returns its
# object name; a malformed file stops the configure step with mkbin's file:line message.
function(openr_ocf_name ocf out_var)
  _openr_mkbin(mkbin)
  if(NOT mkbin OR NOT EXISTS "${mkbin}")
    message(FATAL_ERROR "openr_ocf_name: mkbin not found (${mkbin})")
  endif()
  execute_process(COMMAND sh "${mkbin}" --ocf-name "${ocf}"
                  RESULT_VARIABLE rc OUTPUT_VARIABLE name ERROR_VARIABLE err
                  OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_STRIP_TRAILING_WHITESPACE)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${err}")
  endif()
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS "${ocf}")
  set(${out_var} "${name}" PARENT_SCOPE)
endfunction()

# _openr_link_items(out_var lib ...): library names as link items. Names of this SDK's own
# libraries become -lNAME from OPEN_R/lib (never our targets, whose usage requirements would
# leak our internal include folders into robot code); Sony-only libraries that are not
# there are dropped with a notice; anything else (paths, flags, a team's targets) stays.
function(_openr_link_items out_var)
  set(items)
  foreach(lib IN LISTS ARGN)
    if(lib MATCHES "^-l(.+)$")
      set(name "${CMAKE_MATCH_1}")
    elseif(lib MATCHES "^[A-Za-z0-9_+.-]+$" AND NOT TARGET "${lib}")
      set(name "${lib}")
    elseif(lib STREQUAL "aperios" OR lib STREQUAL "OPENR" OR lib STREQUAL "ObjectComm")
      set(name "${lib}")
    else()
      list(APPEND items "${lib}")
      continue()
    endif()
    if(name IN_LIST OPENR_SONY_ONLY_LIBS AND NOT TARGET "${name}"
       AND NOT EXISTS "${OPENR_LIB_DIR}/lib${name}.so"
       AND NOT EXISTS "${OPENR_LIB_DIR}/lib${name}.a")
      message(STATUS "OPEN-R: lib${name} is not provided by this SDK; not linked")
      continue()
    endif()
    list(APPEND items "-l${name}")
  endforeach()
  set(${out_var} "${items}" PARENT_SCOPE)
endfunction()

# ---------------------------------------------------------------------------------------
# openr_add_object: see the top of this file.
function(openr_add_object)
  cmake_parse_arguments(O "" "TARGET;STUB_CFG;OCF;BIN_NAME"
                        "SOURCES;LIBS;DEFINES;INCLUDE_DIRS" ${ARGN})
  if(O_UNPARSED_ARGUMENTS)
    message(FATAL_ERROR "openr_add_object: unexpected arguments: ${O_UNPARSED_ARGUMENTS}")
  endif()
  if(NOT O_TARGET OR NOT O_OCF OR NOT O_SOURCES)
    message(FATAL_ERROR "openr_add_object: TARGET, OCF and SOURCES are required")
  endif()
  set(name "${O_TARGET}")
  get_filename_component(ocf "${O_OCF}" ABSOLUTE BASE_DIR "${CMAKE_CURRENT_SOURCE_DIR}")
  if(NOT EXISTS "${ocf}")
    message(FATAL_ERROR "openr_add_object(${name}): no such .ocf: ${ocf}")
  endif()
  openr_ocf_name("${ocf}" ocf_name)

  set(gen_dir "${CMAKE_CURRENT_BINARY_DIR}/${name}_stub")
  file(MAKE_DIRECTORY "${gen_dir}")
  set(sources ${O_SOURCES})

  if(O_STUB_CFG)
    get_filename_component(stub_cfg "${O_STUB_CFG}" ABSOLUTE BASE_DIR "${CMAKE_CURRENT_SOURCE_DIR}")
    if(NOT EXISTS "${stub_cfg}")
      message(FATAL_ERROR "openr_add_object(${name}): no such stub.cfg: ${stub_cfg}")
    endif()
    # stubgen2 names its files after the ObjectName line; read it now to know the outputs.
    file(STRINGS "${stub_cfg}" object_lines REGEX "^[ \t]*ObjectName[ \t]*:")
    list(LENGTH object_lines n)
    if(n EQUAL 0)
      message(FATAL_ERROR "${stub_cfg}:1: error: no 'ObjectName : <name>' line")
    endif()
    list(GET object_lines 0 object_line)
    string(REGEX REPLACE "^[ \t]*ObjectName[ \t]*:[ \t]*([A-Za-z_][A-Za-z0-9_]*).*$" "\\1"
           object "${object_line}")
    if(object STREQUAL object_line)
      message(FATAL_ERROR "${stub_cfg}: error: malformed line '${object_line}'")
    endif()
    set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS "${stub_cfg}")

    set(stub_outputs "${gen_dir}/def.h" "${gen_dir}/entry.h" "${gen_dir}/${object}Stub.h"
                     "${gen_dir}/${object}Stub.cc")
    set(stubgen_deps "${stub_cfg}")
    if(OPENR_IN_TREE AND TARGET stubgen2)
      list(APPEND stubgen_deps stubgen2)
    endif()
    add_custom_command(
      OUTPUT ${stub_outputs}
      COMMAND "${OPENR_STUBGEN2}" -o "${gen_dir}" "${stub_cfg}"
      DEPENDS ${stubgen_deps}
      WORKING_DIRECTORY "${gen_dir}"
      COMMENT "stubgen2 ${O_STUB_CFG} (${name})"
      VERBATIM)
    list(APPEND sources ${stub_outputs})
  endif()

  # The object name from the .ocf, as mkbin links it in (C linkage, exported).
  set(line "extern \"C\" __attribute__((visibility(\"default\")))")
  string(APPEND line " const char aibo_ocf_name[] = \"${ocf_name}\";\n")
  file(CONFIGURE OUTPUT "${gen_dir}/aibo_ocf_name.cc" CONTENT "${line}" @ONLY)
  list(APPEND sources "${gen_dir}/aibo_ocf_name.cc")

  add_library(${name} MODULE ${sources})
  # Our own C++17 default must not reach robot code: the standard comes from the flags.
  set_property(TARGET ${name} PROPERTY CXX_STANDARD)
  set_property(TARGET ${name} PROPERTY C_STANDARD)
  # Sony's Makefiles compile with -I. in the object's folder (where stub.cfg and the .ocf
  # live), after the generated stub's folder.
  if(O_STUB_CFG)
    get_filename_component(object_dir "${stub_cfg}" DIRECTORY)
  else()
    get_filename_component(object_dir "${ocf}" DIRECTORY)
  endif()
  set(include_dirs "${gen_dir}" "${object_dir}" "${CMAKE_CURRENT_SOURCE_DIR}")
  foreach(dir IN LISTS O_INCLUDE_DIRS)
    get_filename_component(dir "${dir}" ABSOLUTE BASE_DIR "${CMAKE_CURRENT_SOURCE_DIR}")
    list(APPEND include_dirs "${dir}")
  endforeach()
  foreach(sub IN LISTS OPENR_INCLUDE_SUBDIRS)
    list(APPEND include_dirs "${OPENR_SDK_ROOT}/${sub}")
  endforeach()
  list(REMOVE_DUPLICATES include_dirs)
  target_include_directories(${name} PRIVATE ${include_dirs})
  target_compile_options(${name} PRIVATE "$<$<COMPILE_LANGUAGE:CXX>:${OPENR_CXX_FLAGS}>"
                                         "$<$<COMPILE_LANGUAGE:C>:${OPENR_C_FLAGS}>"
                                         ${OPENR_COMPILE_ONLY_FLAGS})
  if(O_DEFINES)
    target_compile_definitions(${name} PRIVATE ${O_DEFINES})
  endif()

  _openr_link_items(link_items ${O_LIBS} ${OPENR_OBJECT_LIBS} ${OPENR_DEFAULT_LIBS})
  target_link_directories(${name} PRIVATE "${OPENR_LIB_DIR}")
  target_link_options(${name} PRIVATE -fPIC ${OPENR_LINK_FLAGS})
  target_link_libraries(${name} PRIVATE ${link_items})

  if(NOT O_BIN_NAME)
    string(TOUPPER "${name}" upper)
    string(SUBSTRING "${upper}" 0 8 upper)
    set(O_BIN_NAME "${upper}.BIN")
  endif()
  set_target_properties(${name} PROPERTIES
    PREFIX ""
    DEFINE_SYMBOL ""
    SUFFIX ".bin"
    LIBRARY_OUTPUT_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}"
    BUILD_RPATH "${OPENR_LIB_DIR}"
    OPENR_BIN_NAME "${O_BIN_NAME}"
    OPENR_OCF_NAME "${ocf_name}")
  if(OPENR_IN_TREE AND TARGET sdk)
    # The headers are compiled from the SDK root's copy and the libraries linked from its
    # lib folder, so the whole root must be there first.
    add_dependencies(${name} sdk)
  endif()
endfunction()

# ---------------------------------------------------------------------------------------
# openr_add_memory_stick: see the top of this file.

# _openr_copy_tree(src dst outputs_var): one copy command per file, so an edit re-copies it.
function(_openr_copy_tree src dst outputs_var)
  file(GLOB_RECURSE files LIST_DIRECTORIES false CONFIGURE_DEPENDS RELATIVE "${src}" "${src}/*")
  set(outputs ${${outputs_var}})
  foreach(rel IN LISTS files)
    add_custom_command(OUTPUT "${dst}/${rel}"
                       COMMAND "${CMAKE_COMMAND}" -E copy "${src}/${rel}" "${dst}/${rel}"
                       DEPENDS "${src}/${rel}"
                       VERBATIM)
    list(APPEND outputs "${dst}/${rel}")
  endforeach()
  set(${outputs_var} "${outputs}" PARENT_SCOPE)
endfunction()

function(openr_add_memory_stick)
  cmake_parse_arguments(M "" "TARGET;DIR;CONF_DIR;DATA_DIR" "OBJECTS" ${ARGN})
  if(M_UNPARSED_ARGUMENTS)
    message(FATAL_ERROR "openr_add_memory_stick: unexpected arguments: ${M_UNPARSED_ARGUMENTS}")
  endif()
  if(NOT M_TARGET OR NOT M_DIR OR NOT M_CONF_DIR)
    message(FATAL_ERROR "openr_add_memory_stick: TARGET, DIR and CONF_DIR are required")
  endif()
  find_program(OPENR_GZIP gzip REQUIRED)
  get_filename_component(dir "${M_DIR}" ABSOLUTE BASE_DIR "${CMAKE_CURRENT_BINARY_DIR}")
  get_filename_component(conf "${M_CONF_DIR}" ABSOLUTE BASE_DIR "${CMAKE_CURRENT_SOURCE_DIR}")
  if(NOT IS_DIRECTORY "${conf}")
    message(FATAL_ERROR "openr_add_memory_stick(${M_TARGET}): no such CONF_DIR: ${conf}")
  endif()
  set(mw "${dir}/OPEN-R/MW")

  set(outputs)
  _openr_copy_tree("${conf}" "${mw}/CONF" outputs)
  if(M_DATA_DIR)
    get_filename_component(data "${M_DATA_DIR}" ABSOLUTE BASE_DIR "${CMAKE_CURRENT_SOURCE_DIR}")
    if(NOT IS_DIRECTORY "${data}")
      message(FATAL_ERROR "openr_add_memory_stick(${M_TARGET}): no such DATA_DIR: ${data}")
    endif()
    _openr_copy_tree("${data}" "${mw}/DATA" outputs)
  endif()

  foreach(object IN LISTS M_OBJECTS)
    if(NOT TARGET "${object}")
      message(FATAL_ERROR "openr_add_memory_stick(${M_TARGET}): ${object} is not a target "
                          "(add it with openr_add_object first)")
    endif()
    get_target_property(bin_name "${object}" OPENR_BIN_NAME)
    if(NOT bin_name)
      message(FATAL_ERROR "openr_add_memory_stick(${M_TARGET}): ${object} was not made by "
                          "openr_add_object")
    endif()
    set(out "${mw}/OBJS/${bin_name}")
    add_custom_command(
      OUTPUT "${out}"
      COMMAND sh -c [[mkdir -p "$(dirname "$2")" && "$0" -c -n "$1" > "$2.tmp" && mv "$2.tmp" "$2"]]
              "${OPENR_GZIP}" "$<TARGET_FILE:${object}>" "${out}"
      DEPENDS "${object}" "$<TARGET_FILE:${object}>"
      COMMENT "gzip ${object} -> ${out}"
      VERBATIM)
    list(APPEND outputs "${out}")
  endforeach()

  add_custom_target(${M_TARGET} ALL
    COMMAND "${CMAKE_COMMAND}" -E make_directory "${mw}/CONF" "${mw}/OBJS" "${mw}/DATA"
    DEPENDS ${outputs}
    COMMENT "Memory stick ${dir}"
    VERBATIM)
endfunction()
