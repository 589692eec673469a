// ms_files.h: the libc file calls that robot objects reach through /MS
// paths, and the wrappers that map them onto the host's memory-stick folder.
//
// Robot code opens files by their robot path ("/MS/OPEN-R/MW/DATA/P/X.WAV").
// mkbin links every robot object with `-Wl,--wrap=NAME` for each call below
// (the list is OPENR_WRAP_SYMBOLS in cmake/OpenR.cmake, its only copy),
// so the object's references to NAME go to __wrap_NAME in libOPENR.so
// (openr_emu/src/openr/ms_files.cpp), which maps /MS paths with
// aperios::ProcessMsRoot() and then calls libc. Paths outside /MS pass
// through unchanged; a /MS path that does not resolve fails with ENOENT.
#pragma once

#include <dirent.h>
#include <sys/stat.h>
#include <sys/types.h>

#include <cstdio>


// The wrappers, with the signatures of the calls they stand for. open and
// open64 take a mode after flags when flags hold O_CREAT or O_TMPFILE.
extern "C" {
int __wrap_open(const char* path, int flags, ...);
int __wrap_open64(const char* path, int flags, ...);
FILE* __wrap_fopen(const char* path, const char* mode);
FILE* __wrap_fopen64(const char* path, const char* mode);
DIR* __wrap_opendir(const char* path);
int __wrap_stat(const char* path, struct stat* buf);
int __wrap_lstat(const char* path, struct stat* buf);
int __wrap_access(const char* path, int amode);
int __wrap_unlink(const char* path);
int __wrap_remove(const char* path);
int __wrap_rename(const char* old_path, const char* new_path);
int __wrap_mkdir(const char* path, mode_t mode);
int __wrap_rmdir(const char* path);
}
