/* ms_files.h: how the robot's process maps "/MS/..." paths in every file call.
 *
 * Robot code opens files by their robot path ("/MS/OPEN-R/MW/DATA/P/X.WAV"),
 * itself or through any library (std::ifstream, libxml2, zlib). libaperios.so
 * defines the libc file entry points (open, fopen, stat, opendir, mkdir,
 * rename, ... in aperios_emu/src/ms_files.c), which every library of the
 * process binds to before libc's; each maps its path with AperiosMapMsPath
 * and calls libc's own definition. Paths outside /MS pass through unchanged;
 * a /MS path that does not resolve fails with ENOENT. The calls that hand
 * paths back (realpath, canonicalize_file_name, glob, nftw, ftw) give robot
 * paths again, with the stick's own spelling of each name; glob matches the
 * letters of its pattern in either case, as FAT does.
 *
 * C and C++ alike include this header. */
#pragma once

#ifdef __cplusplus
extern "C" {
#endif

/* Maps one path of a file call through aperios::ProcessMsRoot().
 *   0   not a robot path (or one met while mapping another): pass it on as it is;
 *   1   a robot path: *host is the host path, malloc()ed, for the caller to free();
 *  -1   a robot path that does not resolve (or no stick is set): errno is set.
 * create is nonzero when the call may create the last component (open with
 * O_CREAT, fopen for writing, mkdir, rename's target): its parent must exist,
 * and an entry of the same name in another case is reused, as on FAT. */
int AperiosMapMsPath(const char* path, int create, char** host);

/* Whether path is "/MS" or under it, ignoring case: 1 or 0. */
int AperiosIsRobotPath(const char* path);

/* The robot path ("/MS/...") of a canonical host path inside the stick:
 *   1   *robot is it, malloc()ed, for the caller to free();
 *   0   the path is not inside the stick (or no stick is set). */
int AperiosRobotPathOf(const char* host, char** robot);

#ifdef __cplusplus
}
#endif
