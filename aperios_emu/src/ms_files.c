/* ms_files.c: the libc file entry points of the robot's process, which make
 * "/MS/..." paths reach the host folder that stands for the memory stick.
 *
 * On the robot every file call of every library went through Aperios' one
 * file layer: the object's own fopen, libstdc++'s std::ifstream, a bundled
 * libxml2 or zlib alike. Here libaperios.so defines the libc functions
 * themselves. It comes before libc in the process's global lookup scope (the
 * runner and every test that links it have it as a direct dependency, and
 * libc is always last), so every library's calls bind here, those of objects
 * dlopen()ed later too. Each function maps a /MS path through
 * AperiosMapMsPath (ms_files.cpp) and calls the next definition, libc's,
 * found with dlsym(RTLD_NEXT). Paths outside /MS pass through untouched.
 *
 * This is C so that the compiler checks every definition against glibc's own
 * declaration. glibc before 2.33 had stat and its kin only as inline wrappers
 * over __xstat and friends; host libraries built against it still call those,
 * and glibc 2.33 and newer keep them only as compatibility symbols, which
 * dlsym does not return: they are mapped here onto the plain calls. */
#define _GNU_SOURCE 1
#undef _FORTIFY_SOURCE

#include <dirent.h>
#include <dlfcn.h>
#include <errno.h>
#include <fcntl.h>
#include <ftw.h>
#include <glob.h>
#include <limits.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/types.h>
#include <unistd.h>

#include "aperios/ms_files.h"

/* The next definition of name after this library's, looked up once. A benign
 * race: two threads may both look it up and store the same pointer. */
static void* NextSymbol(void** slot, const char* name) {
    void* found = __atomic_load_n(slot, __ATOMIC_ACQUIRE);
    if (found == NULL) {
        found = dlsym(RTLD_NEXT, name);
        __atomic_store_n(slot, found, __ATOMIC_RELEASE);
    }
    return found;
}

#define NEXT(name)                                                               \
    static void* next_slot_##name;                                               \
    __typeof__(&name) next_##name = (__typeof__(&name))NextSymbol(&next_slot_##name, #name); \
    if (next_##name == NULL) {                                    \
        errno = ENOSYS;                                           \
        return FAIL;                                              \
    }

/* A mapped path: host is what the call hands on; owned is freed afterwards. */
typedef struct {
    const char* host;
    char* owned;
} Mapped;

/* Maps path; 0 when the call must fail (errno set), 1 otherwise. */
static int Map(const char* path, int create, Mapped* out) {
    out->host = path;
    out->owned = NULL;
    int status = AperiosMapMsPath(path, create, &out->owned);
    if (status < 0) return 0;
    if (status > 0) out->host = out->owned;
    return 1;
}

static void Unmap(Mapped* m) {
    int saved = errno;
    free(m->owned);
    errno = saved;
}

static int OpenCreates(int flags) { return (flags & O_CREAT) != 0; }

static int OpenTakesMode(int flags) {
#ifdef O_TMPFILE
    if ((flags & O_TMPFILE) == O_TMPFILE) return 1;
#endif
    return (flags & O_CREAT) != 0;
}

/* fopen modes "w..." and "a..." create the file; "r..." needs it to exist. */
static int FopenCreates(const char* mode) {
    return mode != NULL && (mode[0] == 'w' || mode[0] == 'a');
}

/* One path, the call's own failure value FAIL, create or not. */
#define ONE_PATH(name, create, path, ...)        \
    NEXT(name)                                   \
    Mapped m;                                    \
    if (!Map(path, create, &m)) return FAIL;     \
    __typeof__(next_##name(m.host, ##__VA_ARGS__)) result = next_##name(m.host, ##__VA_ARGS__); \
    Unmap(&m);                                   \
    return result;

#define FAIL (-1)

/* mode_t is promoted to int through "...", as glibc's own open reads it. */
#define READ_MODE(flags)                          \
    mode_t mode = 0;                              \
    if (OpenTakesMode(flags)) {                   \
        va_list args;                             \
        va_start(args, flags);                    \
        mode = (mode_t)va_arg(args, int);         \
        va_end(args);                             \
    }


int open(const char* path, int flags, ...) {
    READ_MODE(flags)
    ONE_PATH(open, OpenCreates(flags), path, flags, mode)
}

int open64(const char* path, int flags, ...) {
    READ_MODE(flags)
    ONE_PATH(open64, OpenCreates(flags), path, flags, mode)
}

int openat(int dirfd, const char* path, int flags, ...) {
    READ_MODE(flags)
    NEXT(openat)
    Mapped m;
    if (!Map(path, OpenCreates(flags), &m)) return FAIL;
    int result = next_openat(dirfd, m.host, flags, mode);
    Unmap(&m);
    return result;
}

int openat64(int dirfd, const char* path, int flags, ...) {
    READ_MODE(flags)
    NEXT(openat64)
    Mapped m;
    if (!Map(path, OpenCreates(flags), &m)) return FAIL;
    int result = next_openat64(dirfd, m.host, flags, mode);
    Unmap(&m);
    return result;
}

/* The fortified opens that host libraries built with _FORTIFY_SOURCE call. */
int __open_2(const char* path, int flags);
int __open64_2(const char* path, int flags);
int __openat_2(int dirfd, const char* path, int flags);
int __openat64_2(int dirfd, const char* path, int flags);

int __open_2(const char* path, int flags) {
    ONE_PATH(__open_2, OpenCreates(flags), path, flags)
}

int __open64_2(const char* path, int flags) {
    ONE_PATH(__open64_2, OpenCreates(flags), path, flags)
}

int __openat_2(int dirfd, const char* path, int flags) {
    NEXT(__openat_2)
    Mapped m;
    if (!Map(path, OpenCreates(flags), &m)) return FAIL;
    int result = next___openat_2(dirfd, m.host, flags);
    Unmap(&m);
    return result;
}

int __openat64_2(int dirfd, const char* path, int flags) {
    NEXT(__openat64_2)
    Mapped m;
    if (!Map(path, OpenCreates(flags), &m)) return FAIL;
    int result = next___openat64_2(dirfd, m.host, flags);
    Unmap(&m);
    return result;
}

int creat(const char* path, mode_t mode) {
    ONE_PATH(creat, 1, path, mode)
}

int creat64(const char* path, mode_t mode) {
    ONE_PATH(creat64, 1, path, mode)
}

int stat(const char* path, struct stat* buf) {
    ONE_PATH(stat, 0, path, buf)
}

int stat64(const char* path, struct stat64* buf) {
    ONE_PATH(stat64, 0, path, buf)
}

int lstat(const char* path, struct stat* buf) {
    ONE_PATH(lstat, 0, path, buf)
}

int lstat64(const char* path, struct stat64* buf) {
    ONE_PATH(lstat64, 0, path, buf)
}

int fstatat(int dirfd, const char* path, struct stat* buf, int flags) {
    NEXT(fstatat)
    Mapped m;
    if (!Map(path, 0, &m)) return FAIL;
    int result = next_fstatat(dirfd, m.host, buf, flags);
    Unmap(&m);
    return result;
}

int fstatat64(int dirfd, const char* path, struct stat64* buf, int flags) {
    NEXT(fstatat64)
    Mapped m;
    if (!Map(path, 0, &m)) return FAIL;
    int result = next_fstatat64(dirfd, m.host, buf, flags);
    Unmap(&m);
    return result;
}

int statx(int dirfd, const char* path, int flags, unsigned int mask, struct statx* buf) {
    NEXT(statx)
    Mapped m;
    if (!Map(path, 0, &m)) return FAIL;
    int result = next_statx(dirfd, m.host, flags, mask, buf);
    Unmap(&m);
    return result;
}

/* glibc before 2.33: stat(p, b) was __xstat(_STAT_VER, p, b). On x86-64 the one
 * version glibc accepts gives struct stat as stat() fills it. */
int __xstat(int ver, const char* path, struct stat* buf);
int __xstat64(int ver, const char* path, struct stat64* buf);
int __lxstat(int ver, const char* path, struct stat* buf);
int __lxstat64(int ver, const char* path, struct stat64* buf);
int __fxstatat(int ver, int dirfd, const char* path, struct stat* buf, int flags);
int __fxstatat64(int ver, int dirfd, const char* path, struct stat64* buf, int flags);

int __xstat(int ver, const char* path, struct stat* buf) { return stat(path, buf); }
int __xstat64(int ver, const char* path, struct stat64* buf) { return stat64(path, buf); }
int __lxstat(int ver, const char* path, struct stat* buf) { return lstat(path, buf); }
int __lxstat64(int ver, const char* path, struct stat64* buf) { return lstat64(path, buf); }
int __fxstatat(int ver, int dirfd, const char* path, struct stat* buf, int flags) {
    return fstatat(dirfd, path, buf, flags);
}
int __fxstatat64(int ver, int dirfd, const char* path, struct stat64* buf, int flags) {
    return fstatat64(dirfd, path, buf, flags);
}

int access(const char* path, int amode) {
    ONE_PATH(access, 0, path, amode)
}

int euidaccess(const char* path, int amode) {
    ONE_PATH(euidaccess, 0, path, amode)
}

int eaccess(const char* path, int amode) {
    ONE_PATH(eaccess, 0, path, amode)
}

int faccessat(int dirfd, const char* path, int amode, int flags) {
    NEXT(faccessat)
    Mapped m;
    if (!Map(path, 0, &m)) return FAIL;
    int result = next_faccessat(dirfd, m.host, amode, flags);
    Unmap(&m);
    return result;
}

int unlink(const char* path) { ONE_PATH(unlink, 0, path) }

int unlinkat(int dirfd, const char* path, int flags) {
    NEXT(unlinkat)
    Mapped m;
    if (!Map(path, 0, &m)) return FAIL;
    int result = next_unlinkat(dirfd, m.host, flags);
    Unmap(&m);
    return result;
}

int remove(const char* path) { ONE_PATH(remove, 0, path) }

int rmdir(const char* path) { ONE_PATH(rmdir, 0, path) }

int mkdir(const char* path, mode_t mode) {
    ONE_PATH(mkdir, 1, path, mode)
}

int mkdirat(int dirfd, const char* path, mode_t mode) {
    NEXT(mkdirat)
    Mapped m;
    if (!Map(path, 1, &m)) return FAIL;
    int result = next_mkdirat(dirfd, m.host, mode);
    Unmap(&m);
    return result;
}

int chdir(const char* path) { ONE_PATH(chdir, 0, path) }

int chmod(const char* path, mode_t mode) {
    ONE_PATH(chmod, 0, path, mode)
}

int truncate(const char* path, off_t length) {
    ONE_PATH(truncate, 0, path, length)
}

int truncate64(const char* path, off64_t length) {
    ONE_PATH(truncate64, 0, path, length)
}

/* rename and renameat: the source must exist, the target may be created. */
#define TWO_PATHS(call)                              \
    Mapped from, to;                                 \
    if (!Map(old_path, 0, &from)) return FAIL;       \
    if (!Map(new_path, 1, &to)) {                    \
        Unmap(&from);                                \
        return FAIL;                                 \
    }                                                \
    int result = call;                               \
    Unmap(&from);                                    \
    Unmap(&to);                                      \
    return result;

int rename(const char* old_path, const char* new_path) {
    NEXT(rename)
    TWO_PATHS(next_rename(from.host, to.host))
}

int renameat(int old_dirfd, const char* old_path, int new_dirfd, const char* new_path) {
    NEXT(renameat)
    TWO_PATHS(next_renameat(old_dirfd, from.host, new_dirfd, to.host))
}

int renameat2(int old_dirfd, const char* old_path, int new_dirfd, const char* new_path,
              unsigned int flags) {
    NEXT(renameat2)
    TWO_PATHS(next_renameat2(old_dirfd, from.host, new_dirfd, to.host, flags))
}

#undef FAIL
#define FAIL NULL

FILE* fopen(const char* path, const char* mode) {
    ONE_PATH(fopen, FopenCreates(mode), path, mode)
}

FILE* fopen64(const char* path, const char* mode) {
    ONE_PATH(fopen64, FopenCreates(mode), path, mode)
}

/* A null path reopens the stream's own file with a new mode: nothing to map. */
FILE* freopen(const char* path, const char* mode, FILE* stream) {
    ONE_PATH(freopen, FopenCreates(mode), path, mode, stream)
}

FILE* freopen64(const char* path, const char* mode, FILE* stream) {
    ONE_PATH(freopen64, FopenCreates(mode), path, mode, stream)
}

DIR* opendir(const char* path) { ONE_PATH(opendir, 0, path) }

#undef FAIL
#define FAIL (-1)

typedef int (*ScandirFilter)(const struct dirent*);
typedef int (*ScandirCompare)(const struct dirent**, const struct dirent**);
typedef int (*Scandir64Filter)(const struct dirent64*);
typedef int (*Scandir64Compare)(const struct dirent64**, const struct dirent64**);

int scandir(const char* path, struct dirent*** names, ScandirFilter filter,
            ScandirCompare compare) {
    ONE_PATH(scandir, 0, path, names, filter, compare)
}

int scandir64(const char* path, struct dirent64*** names, Scandir64Filter filter,
              Scandir64Compare compare) {
    ONE_PATH(scandir64, 0, path, names, filter, compare)
}

/* ---- Calls that hand paths back: realpath, glob, nftw and ftw. What they return or pass to a
 * callback is a robot path again ("/MS/..." with the stick's own spelling of each name), so
 * that the program can open it in turn; a host path comes back only where the stick's tree
 * links out of it. */

/* The robot path of a host path inside the stick, malloc()ed; NULL when it is outside. */
static char* RobotPathOf(const char* host) {
    char* robot = NULL;
    return AperiosRobotPathOf(host, &robot) > 0 ? robot : NULL;
}

#undef FAIL
#define FAIL NULL

char* realpath(const char* path, char* resolved) {
    NEXT(realpath)
    if (path == NULL || AperiosIsRobotPath(path) == 0) return next_realpath(path, resolved);
    Mapped m;
    if (!Map(path, 0, &m)) return NULL;
    char* host = next_realpath(m.host, NULL);
    Unmap(&m);
    if (host == NULL) return NULL;
    char* robot = RobotPathOf(host);
    char* out = robot != NULL ? robot : host;
    if (robot != NULL) free(host);
    if (resolved == NULL) return out;
    if (strlen(out) >= PATH_MAX) {
        free(out);
        errno = ENAMETOOLONG;
        return NULL;
    }
    strcpy(resolved, out);
    free(out);
    return resolved;
}

char* canonicalize_file_name(const char* path) { return realpath(path, NULL); }

#undef FAIL
#define FAIL (-1)

/* A glob pattern's letters matched in either case, as FAT matches names: "*.wav" becomes
 * "*.[wW][aA][vV]"; a letter inside brackets gets its other case beside it; escapes and the
 * rest stay. malloc()ed. */
static char* EitherCase(const char* pattern) {
    size_t n = strlen(pattern);
    char* out = malloc(4 * n + 1);
    if (out == NULL) return NULL;
    size_t o = 0;
    int in_brackets = 0;
    for (size_t i = 0; i < n; ++i) {
        char c = pattern[i];
        int letter = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z');
        char other = (char)(c ^ 0x20);
        if (c == '\\' && i + 1 < n) {
            out[o++] = c;
            out[o++] = pattern[++i];
        } else if (!in_brackets && c == '[') {
            in_brackets = 1;
            out[o++] = c;
            if (i + 1 < n && (pattern[i + 1] == '!' || pattern[i + 1] == '^')) out[o++] = pattern[++i];
            if (i + 1 < n && pattern[i + 1] == ']') out[o++] = pattern[++i];
        } else if (in_brackets && c == ']') {
            in_brackets = 0;
            out[o++] = c;
        } else if (letter && in_brackets) {
            out[o++] = c;
            out[o++] = other;
        } else if (letter) {
            out[o++] = '[';
            out[o++] = c;
            out[o++] = other;
            out[o++] = ']';
        } else {
            out[o++] = c;
        }
    }
    out[o] = '\0';
    return out;
}

/* The end of a pattern's leading directories that hold no wildcard: for the pattern of every
 * WAV file in /MS/OPEN-R/MW/DATA/P, the end of "/MS/OPEN-R/MW/DATA/P". */
static size_t LiteralDirectories(const char* pattern) {
    size_t end = 0;
    for (size_t i = 0; pattern[i] != '\0'; ++i) {
        char c = pattern[i];
        if (c == '*' || c == '?' || c == '[' || c == '\\') break;
        if (c == '/') end = i;
    }
    return end;
}

/* glob and glob64 alike: the literal directories mapped, the rest matched in either case
 * under them, each match handed back under the directories as the pattern spelt them. */
#define GLOB_BODY(name, glob_type)                                                          \
    NEXT(name)                                                                              \
    if (pattern == NULL || AperiosIsRobotPath(pattern) == 0)                                \
        return next_##name(pattern, flags, errfunc, pglob);                                 \
    size_t dirs = LiteralDirectories(pattern);                                              \
    if (pattern[dirs] != '/') return GLOB_NOMATCH; /* "/MS" alone, or a wildcard in it */   \
    char* prefix = strndup(pattern, dirs);                                                  \
    if (prefix == NULL) return GLOB_NOSPACE;                                                \
    Mapped m;                                                                               \
    int mapped = Map(prefix, 0, &m);                                                        \
    if (!mapped) {                                                                          \
        free(prefix);                                                                       \
        return GLOB_NOMATCH;                                                                \
    }                                                                                       \
    char* rest = EitherCase(pattern + dirs);                                                \
    size_t host_length = strlen(m.host);                                                    \
    char* host_pattern = rest != NULL ? malloc(host_length + strlen(rest) + 1) : NULL;      \
    if (host_pattern == NULL) {                                                             \
        free(rest);                                                                         \
        free(prefix);                                                                       \
        Unmap(&m);                                                                          \
        return GLOB_NOSPACE;                                                                \
    }                                                                                       \
    strcpy(host_pattern, m.host);                                                           \
    strcat(host_pattern, rest);                                                             \
    size_t before = (flags & GLOB_APPEND) ? pglob->gl_pathc : 0;                            \
    int result = next_##name(host_pattern, flags & ~GLOB_NOCHECK, errfunc, pglob);          \
    if (result == 0) {                                                                      \
        size_t offs = (flags & GLOB_DOOFFS) ? pglob->gl_offs : 0;                           \
        for (size_t i = before; i < pglob->gl_pathc; ++i) {                                 \
            char* match = pglob->gl_pathv[offs + i];                                        \
            if (strncmp(match, m.host, host_length) != 0) continue;                         \
            char* robot = malloc(dirs + strlen(match + host_length) + 1);                   \
            if (robot == NULL) continue;                                                    \
            memcpy(robot, pattern, dirs);                                                   \
            strcpy(robot + dirs, match + host_length);                                      \
            free(match);                                                                    \
            pglob->gl_pathv[offs + i] = robot;                                              \
        }                                                                                   \
    } else if (result == GLOB_NOMATCH && (flags & GLOB_NOCHECK)) {                          \
        result = next_##name(pattern, flags, errfunc, pglob);                               \
    }                                                                                       \
    free(host_pattern);                                                                     \
    free(rest);                                                                             \
    free(prefix);                                                                           \
    Unmap(&m);                                                                              \
    return result;

int glob(const char* pattern, int flags, int (*errfunc)(const char*, int), glob_t* pglob) {
    GLOB_BODY(glob, glob_t)
}

int glob64(const char* pattern, int flags, int (*errfunc)(const char*, int), glob64_t* pglob) {
    GLOB_BODY(glob64, glob64_t)
}

/* nftw and ftw: the walk runs over the host folder; each path the callback gets is the robot
 * path, and FTW's base moves with it. The callback and the two prefixes of the walk under
 * way are the thread's; a walk started inside a callback keeps its own and gives the outer
 * one back when it ends. */
typedef int (*NftwCallback)(const char*, const struct stat*, int, struct FTW*);
typedef int (*Nftw64Callback)(const char*, const struct stat64*, int, struct FTW*);
typedef int (*FtwCallback)(const char*, const struct stat*, int);
typedef int (*Ftw64Callback)(const char*, const struct stat64*, int);

typedef struct {
    void* callback;
    const char* host;
    size_t host_length;
    const char* robot;
    size_t robot_length;
} Walk;

static __thread Walk t_walk;

/* The robot path of a host path the walk reached, malloc()ed; NULL (ENOMEM) on failure. */
static char* WalkPath(const char* fpath) {
    const char* tail = strncmp(fpath, t_walk.host, t_walk.host_length) == 0 ? fpath + t_walk.host_length : NULL;
    if (tail == NULL) return strdup(fpath);
    char* out = malloc(t_walk.robot_length + strlen(tail) + 1);
    if (out == NULL) return NULL;
    memcpy(out, t_walk.robot, t_walk.robot_length);
    strcpy(out + t_walk.robot_length, tail);
    return out;
}

#define WALK_CALL(callback_type, ...)                                        \
    char* robot = WalkPath(fpath);                                           \
    if (robot == NULL) return -1;                                            \
    int result = ((callback_type)t_walk.callback)(robot, __VA_ARGS__);       \
    free(robot);                                                             \
    return result;

static int NftwTrampoline(const char* fpath, const struct stat* sb, int type, struct FTW* ftw) {
    struct FTW moved = *ftw;
    moved.base = (int)(moved.base + (long)t_walk.robot_length - (long)t_walk.host_length);
    WALK_CALL(NftwCallback, sb, type, &moved)
}

static int Nftw64Trampoline(const char* fpath, const struct stat64* sb, int type, struct FTW* ftw) {
    struct FTW moved = *ftw;
    moved.base = (int)(moved.base + (long)t_walk.robot_length - (long)t_walk.host_length);
    WALK_CALL(Nftw64Callback, sb, type, &moved)
}

static int FtwTrampoline(const char* fpath, const struct stat* sb, int type) {
    WALK_CALL(FtwCallback, sb, type)
}

static int Ftw64Trampoline(const char* fpath, const struct stat64* sb, int type) {
    WALK_CALL(Ftw64Callback, sb, type)
}

/* The walk's robot prefix is the path as given, less a trailing '/'. */
#define WALK_BODY(name, trampoline, ...)                                   \
    NEXT(name)                                                             \
    if (AperiosIsRobotPath(path) == 0)                                     \
        return next_##name(path, fn, __VA_ARGS__);                         \
    Mapped m;                                                              \
    if (!Map(path, 0, &m)) return -1;                                      \
    Walk outer = t_walk;                                                   \
    size_t robot_length = strlen(path);                                    \
    while (robot_length > 1 && path[robot_length - 1] == '/') --robot_length; \
    t_walk.callback = (void*)fn;                                           \
    t_walk.host = m.host;                                                  \
    t_walk.host_length = strlen(m.host);                                   \
    t_walk.robot = path;                                                   \
    t_walk.robot_length = robot_length;                                    \
    int result = next_##name(m.host, trampoline, __VA_ARGS__);             \
    t_walk = outer;                                                        \
    Unmap(&m);                                                             \
    return result;

int nftw(const char* path, NftwCallback fn, int nopenfd, int flags) {
    WALK_BODY(nftw, NftwTrampoline, nopenfd, flags)
}

int nftw64(const char* path, Nftw64Callback fn, int nopenfd, int flags) {
    WALK_BODY(nftw64, Nftw64Trampoline, nopenfd, flags)
}

int ftw(const char* path, FtwCallback fn, int nopenfd) {
    WALK_BODY(ftw, FtwTrampoline, nopenfd)
}

int ftw64(const char* path, Ftw64Callback fn, int nopenfd) {
    WALK_BODY(ftw64, Ftw64Trampoline, nopenfd)
}
