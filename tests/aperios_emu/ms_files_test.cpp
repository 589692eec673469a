// Tests the libc file entry points of libaperios (aperios_emu/src/ms_files.c,
// ms_files.cpp). This binary links libaperios and nothing else special, as
// the runner does, so its plain fopen(), open(), stat() ..., libstdc++'s
// std::ifstream and zlib's gzopen all go through them: /MS paths reach the
// stick folder set with SetProcessMsRoot, matched ignoring case; other paths
// pass through; an unresolved /MS path fails with ENOENT.
#include "aperios/ms_files.h"

#include <dirent.h>
#include <fcntl.h>
#include <ftw.h>
#include <glob.h>
#include <gtest/gtest.h>
#include <stdlib.h>
#include <sys/stat.h>
#include <unistd.h>
#include <zlib.h>

#ifdef AIBO_HAVE_LIBXML2
#include <libxml/parser.h>
#include <libxml/tree.h>
#endif

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "aperios/ms_path.h"

namespace {

namespace fs = std::filesystem;

std::string ReadAll(const fs::path& file) {
    std::ifstream in(file, std::ios::binary);
    std::ostringstream out;
    out << in.rdbuf();
    return out.str();
}

// A stick tree MS/ with mixed-case names in a scratch folder, set as the
// process's stick for each test.
class MsFilesTest : public ::testing::Test {
protected:
    void SetUp() override {
        std::string pattern = (fs::path(::testing::TempDir()) / "ms_files_test.XXXXXX").string();
        ASSERT_NE(::mkdtemp(pattern.data()), nullptr);
        m_scratch = pattern;
        m_root = m_scratch / "MS";
        m_data = m_root / "OPEN-R/MW/DATA/P";
        fs::create_directories(m_data);
        fs::create_directories(m_root / "OPEN-R/MW/DATA/E");
        std::ofstream(m_data / "HELLO.TXT") << "hello";
        std::ofstream(m_scratch / "outside.txt") << "outside";
        aperios::SetProcessMsRoot(m_root);
    }

    void TearDown() override {
        aperios::SetProcessMsRoot(std::nullopt);
        std::error_code ec;
        fs::remove_all(m_scratch, ec);
    }

    fs::path m_scratch;
    fs::path m_root;
    fs::path m_data;
};

TEST_F(MsFilesTest, FopenReadsARobotPathIgnoringCase) {
    for (const char* path : {"/MS/OPEN-R/MW/DATA/P/HELLO.TXT", "/ms/open-r/mw/data/p/hello.txt"}) {
        SCOPED_TRACE(path);
        FILE* f = fopen(path, "r");
        ASSERT_NE(f, nullptr) << strerror(errno);
        char buf[16] = {};
        EXPECT_EQ(fread(buf, 1, sizeof buf - 1, f), 5u);
        EXPECT_STREQ(buf, "hello");
        fclose(f);
    }
    FILE* f = fopen64("/MS/OPEN-R/MW/DATA/P/Hello.Txt", "rb");
    ASSERT_NE(f, nullptr) << strerror(errno);
    fclose(f);
}

TEST_F(MsFilesTest, FopenForWritingCreatesWithTheGivenName) {
    FILE* f = fopen("/MS/OPEN-R/MW/DATA/P/New.Txt", "w");
    ASSERT_NE(f, nullptr) << strerror(errno);
    fputs("new", f);
    fclose(f);
    EXPECT_EQ(ReadAll(m_data / "New.Txt"), "new");

    f = fopen64("/MS/OPEN-R/MW/DATA/E/LOG64.TXT", "a");
    ASSERT_NE(f, nullptr) << strerror(errno);
    fclose(f);
    EXPECT_TRUE(fs::exists(m_root / "OPEN-R/MW/DATA/E/LOG64.TXT"));
}

TEST_F(MsFilesTest, FopenForAppendingReusesTheExistingFile) {
    // On FAT, hello.txt and HELLO.TXT are one file.
    FILE* f = fopen("/MS/open-r/mw/data/p/hello.txt", "a");
    ASSERT_NE(f, nullptr) << strerror(errno);
    fputs(" again", f);
    fclose(f);
    EXPECT_EQ(ReadAll(m_data / "HELLO.TXT"), "hello again");
    EXPECT_FALSE(fs::exists(m_data / "hello.txt"));
}

TEST_F(MsFilesTest, MissingRobotPathsFailWithEnoent) {
    errno = 0;
    EXPECT_EQ(fopen("/MS/OPEN-R/MW/DATA/P/LOST.WAV", "r"), nullptr);
    EXPECT_EQ(errno, ENOENT);
    errno = 0;
    EXPECT_EQ(fopen("/MS/OPEN-R/MW/NODIR/NEW.TXT", "w"), nullptr);
    EXPECT_EQ(errno, ENOENT);
    errno = 0;
    EXPECT_EQ(open("/MS/OPEN-R/MW/DATA/P/LOST.WAV", O_RDONLY), -1);
    EXPECT_EQ(errno, ENOENT);
    errno = 0;
    EXPECT_EQ(opendir("/MS/OPEN-R/NOPE"), nullptr);
    EXPECT_EQ(errno, ENOENT);
    struct stat st;
    errno = 0;
    EXPECT_EQ(stat("/MS/OPEN-R/MW/DATA/P/LOST.WAV", &st), -1);
    EXPECT_EQ(errno, ENOENT);
    errno = 0;
    EXPECT_EQ(access("/MS/OPEN-R/MW/DATA/P/LOST.WAV", F_OK), -1);
    EXPECT_EQ(errno, ENOENT);
}

TEST_F(MsFilesTest, EscapingTheStickFailsWithEnoent) {
    errno = 0;
    EXPECT_EQ(fopen("/MS/../outside.txt", "r"), nullptr);
    EXPECT_EQ(errno, ENOENT);
    errno = 0;
    EXPECT_EQ(fopen("/MS/OPEN-R/../../outside.txt", "w"), nullptr);
    EXPECT_EQ(errno, ENOENT);
    EXPECT_EQ(ReadAll(m_scratch / "outside.txt"), "outside");
}

TEST_F(MsFilesTest, OpenReadsAndCreatesWithTheMode) {
    int fd = open("/ms/open-r/mw/data/p/hello.txt", O_RDONLY);
    ASSERT_GE(fd, 0) << strerror(errno);
    char buf[8] = {};
    EXPECT_EQ(read(fd, buf, 5), 5);
    EXPECT_STREQ(buf, "hello");
    close(fd);

    mode_t old_mask = umask(022);
    fd = open("/MS/OPEN-R/MW/DATA/E/CREATED.BIN", O_WRONLY | O_CREAT | O_TRUNC, 0640);
    int fd64 = open64("/MS/OPEN-R/MW/DATA/E/CREAT64.BIN", O_WRONLY | O_CREAT, 0600);
    umask(old_mask);
    ASSERT_GE(fd, 0) << strerror(errno);
    ASSERT_GE(fd64, 0) << strerror(errno);
    close(fd);
    close(fd64);
    struct stat st;
    ASSERT_EQ(::stat((m_root / "OPEN-R/MW/DATA/E/CREATED.BIN").c_str(), &st), 0);
    EXPECT_EQ(st.st_mode & 0777, 0640u);
    ASSERT_EQ(::stat((m_root / "OPEN-R/MW/DATA/E/CREAT64.BIN").c_str(), &st), 0);
    EXPECT_EQ(st.st_mode & 0777, 0600u);

    fd = open64("/MS/OPEN-R/MW/DATA/P/HELLO.TXT", O_RDONLY);
    ASSERT_GE(fd, 0) << strerror(errno);
    close(fd);
}

TEST_F(MsFilesTest, OpendirListsAStickFolder) {
    DIR* dir = opendir("/MS/open-r/mw/data/p");
    ASSERT_NE(dir, nullptr) << strerror(errno);
    std::set<std::string> names;
    while (dirent* entry = readdir(dir)) names.insert(entry->d_name);
    closedir(dir);
    EXPECT_EQ(names.count("HELLO.TXT"), 1u);
}

TEST_F(MsFilesTest, StatLstatAndAccessSeeStickFiles) {
    struct stat st;
    ASSERT_EQ(stat("/MS/OPEN-R/MW/DATA/P/hello.TXT", &st), 0) << strerror(errno);
    EXPECT_TRUE(S_ISREG(st.st_mode));
    EXPECT_EQ(st.st_size, 5);
    ASSERT_EQ(stat("/MS", &st), 0) << strerror(errno);
    EXPECT_TRUE(S_ISDIR(st.st_mode));

    fs::create_symlink(m_data / "HELLO.TXT", m_data / "LINK.TXT");
    ASSERT_EQ(lstat("/MS/OPEN-R/MW/DATA/P/link.txt", &st), 0) << strerror(errno);
    EXPECT_TRUE(S_ISLNK(st.st_mode));

    EXPECT_EQ(access("/MS/OPEN-R/MW/DATA/P/HELLO.TXT", R_OK), 0) << strerror(errno);
}

TEST_F(MsFilesTest, MkdirAndRmdir) {
    ASSERT_EQ(mkdir("/MS/OPEN-R/MW/DATA/E/NewDir", 0755), 0) << strerror(errno);
    EXPECT_TRUE(fs::is_directory(m_root / "OPEN-R/MW/DATA/E/NewDir"));
    // The same name in another case is the same directory.
    errno = 0;
    EXPECT_EQ(mkdir("/MS/OPEN-R/MW/DATA/E/NEWDIR", 0755), -1);
    EXPECT_EQ(errno, EEXIST);
    ASSERT_EQ(rmdir("/ms/open-r/mw/data/e/newdir"), 0) << strerror(errno);
    EXPECT_FALSE(fs::exists(m_root / "OPEN-R/MW/DATA/E/NewDir"));
}

TEST_F(MsFilesTest, UnlinkAndRemove) {
    std::ofstream(m_data / "A.TXT") << "a";
    std::ofstream(m_data / "B.TXT") << "b";
    fs::create_directory(m_data / "EMPTY");
    ASSERT_EQ(unlink("/MS/OPEN-R/MW/DATA/P/a.txt"), 0) << strerror(errno);
    ASSERT_EQ(remove("/MS/OPEN-R/MW/DATA/P/b.txt"), 0) << strerror(errno);
    ASSERT_EQ(remove("/MS/OPEN-R/MW/DATA/P/empty"), 0) << strerror(errno);
    EXPECT_FALSE(fs::exists(m_data / "A.TXT"));
    EXPECT_FALSE(fs::exists(m_data / "B.TXT"));
    EXPECT_FALSE(fs::exists(m_data / "EMPTY"));
    errno = 0;
    EXPECT_EQ(unlink("/MS/OPEN-R/MW/DATA/P/A.TXT"), -1);
    EXPECT_EQ(errno, ENOENT);
}

TEST_F(MsFilesTest, RenameMapsBothPaths) {
    ASSERT_EQ(rename("/ms/open-r/mw/data/p/hello.txt", "/MS/OPEN-R/MW/DATA/E/Moved.txt"), 0)
        << strerror(errno);
    EXPECT_EQ(ReadAll(m_root / "OPEN-R/MW/DATA/E/Moved.txt"), "hello");
    EXPECT_FALSE(fs::exists(m_data / "HELLO.TXT"));

    // Out of the stick to a host path, and back in.
    fs::path host = m_scratch / "host.txt";
    ASSERT_EQ(rename("/MS/OPEN-R/MW/DATA/E/MOVED.TXT", host.c_str()), 0) << strerror(errno);
    EXPECT_TRUE(fs::exists(host));
    ASSERT_EQ(rename(host.c_str(), "/MS/OPEN-R/MW/DATA/P/BACK.TXT"), 0) << strerror(errno);
    EXPECT_EQ(ReadAll(m_data / "BACK.TXT"), "hello");

    errno = 0;
    EXPECT_EQ(rename("/MS/OPEN-R/MW/DATA/P/BACK.TXT", "/MS/OPEN-R/NODIR/X.TXT"), -1);
    EXPECT_EQ(errno, ENOENT);
    EXPECT_TRUE(fs::exists(m_data / "BACK.TXT"));
}

TEST_F(MsFilesTest, HostPathsPassThrough) {
    fs::path host = m_scratch / "outside.txt";
    FILE* f = fopen(host.c_str(), "r");
    ASSERT_NE(f, nullptr) << strerror(errno);
    fclose(f);
    struct stat st;
    EXPECT_EQ(stat(host.c_str(), &st), 0);
    EXPECT_EQ(st.st_size, 7);
    // A host folder named like the stick is still a host path when not at "/".
    fs::path relative_ms = m_scratch / "MS/OPEN-R/MW/DATA/P/HELLO.TXT";
    EXPECT_EQ(access(relative_ms.c_str(), F_OK), 0);
    errno = 0;
    EXPECT_EQ(open((m_scratch / "missing").c_str(), O_RDONLY), -1);
    EXPECT_EQ(errno, ENOENT);
}

TEST_F(MsFilesTest, WithoutAStickEveryRobotPathFails) {
    aperios::SetProcessMsRoot(std::nullopt);
    errno = 0;
    EXPECT_EQ(fopen("/MS/OPEN-R/MW/DATA/P/HELLO.TXT", "r"), nullptr);
    EXPECT_EQ(errno, ENOENT);
    errno = 0;
    EXPECT_EQ(mkdir("/MS/OPEN-R/X", 0755), -1);
    EXPECT_EQ(errno, ENOENT);
    // Host paths still work.
    EXPECT_EQ(access((m_scratch / "outside.txt").c_str(), F_OK), 0);
}

TEST_F(MsFilesTest, StdStreamsOpenRobotPaths) {
    // libstdc++'s basic_filebuf::open calls fopen inside libstdc++.so.
    std::ifstream in("/ms/open-r/mw/data/p/hello.txt");
    ASSERT_TRUE(in.is_open());
    std::string word;
    in >> word;
    EXPECT_EQ(word, "hello");

    std::ofstream("/MS/OPEN-R/MW/DATA/E/Stream.Txt") << "streamed";
    EXPECT_EQ(ReadAll(m_root / "OPEN-R/MW/DATA/E/Stream.Txt"), "streamed");

    std::ifstream missing("/MS/OPEN-R/MW/DATA/P/LOST.WAV");
    EXPECT_FALSE(missing.is_open());
}

TEST_F(MsFilesTest, AHostLibraryOpensRobotPaths) {
    // zlib opens with its own open() call, inside libz.so.
    gzFile out = gzopen("/MS/OPEN-R/MW/DATA/E/PACKED.GZ", "wb");
    ASSERT_NE(out, nullptr) << strerror(errno);
    EXPECT_EQ(gzputs(out, "packed"), 6);
    EXPECT_EQ(gzclose(out), Z_OK);
    ASSERT_TRUE(fs::exists(m_root / "OPEN-R/MW/DATA/E/PACKED.GZ"));

    gzFile in = gzopen("/ms/open-r/mw/data/e/packed.gz", "rb");
    ASSERT_NE(in, nullptr) << strerror(errno);
    char buf[16] = {};
    EXPECT_EQ(gzread(in, buf, sizeof buf - 1), 6);
    EXPECT_STREQ(buf, "packed");
    gzclose(in);
}

#ifdef AIBO_HAVE_LIBXML2
TEST_F(MsFilesTest, LibxmlReadsAndWritesRobotPaths) {
    std::ofstream(m_data / "CAMERA.XML") << "<camera><gain>mid</gain></camera>\n";
    xmlDocPtr doc = xmlReadFile("/ms/open-r/mw/data/p/camera.xml", nullptr, XML_PARSE_NONET);
    ASSERT_NE(doc, nullptr);
    xmlNodePtr root = xmlDocGetRootElement(doc);
    ASSERT_NE(root, nullptr);
    EXPECT_STREQ(reinterpret_cast<const char*>(root->name), "camera");
    EXPECT_GT(xmlSaveFile("/MS/OPEN-R/MW/DATA/E/Saved.Xml", doc), 0);
    xmlFreeDoc(doc);
    EXPECT_NE(ReadAll(m_root / "OPEN-R/MW/DATA/E/Saved.Xml").find("<gain>mid</gain>"),
              std::string::npos);
}
#endif

TEST_F(MsFilesTest, TheAtCallsAndStatxMapAbsoluteRobotPaths) {
    int fd = openat(AT_FDCWD, "/MS/OPEN-R/MW/DATA/P/hello.txt", O_RDONLY);
    ASSERT_GE(fd, 0) << strerror(errno);
    close(fd);
    struct stat st;
    ASSERT_EQ(fstatat(AT_FDCWD, "/ms/open-r/mw/data/p/HELLO.txt", &st, 0), 0) << strerror(errno);
    EXPECT_EQ(st.st_size, 5);
    struct statx stx;
    ASSERT_EQ(statx(AT_FDCWD, "/MS/open-r/MW/data/P/Hello.Txt", 0, STATX_SIZE, &stx), 0)
        << strerror(errno);
    EXPECT_EQ(stx.stx_size, 5u);
    EXPECT_EQ(faccessat(AT_FDCWD, "/MS/OPEN-R/MW/DATA/P/HELLO.TXT", R_OK, 0), 0);
    ASSERT_EQ(mkdirat(AT_FDCWD, "/MS/OPEN-R/MW/DATA/E/AtDir", 0755), 0) << strerror(errno);
    EXPECT_TRUE(fs::is_directory(m_root / "OPEN-R/MW/DATA/E/AtDir"));
    ASSERT_EQ(unlinkat(AT_FDCWD, "/MS/OPEN-R/MW/DATA/E/ATDIR", AT_REMOVEDIR), 0)
        << strerror(errno);
    EXPECT_FALSE(fs::exists(m_root / "OPEN-R/MW/DATA/E/AtDir"));
    errno = 0;
    EXPECT_EQ(openat(AT_FDCWD, "/MS/OPEN-R/MW/DATA/P/LOST.WAV", O_RDONLY), -1);
    EXPECT_EQ(errno, ENOENT);
}

}  // namespace

// The entry points of older and fortified builds, which host libraries may call. glibc
// 2.33 and newer declare none of the __xstat family, so they are declared here.
extern "C" {
int __xstat(int ver, const char* path, struct stat* buf);
int __lxstat(int ver, const char* path, struct stat* buf);
int __open_2(const char* path, int flags);
}

namespace {

TEST_F(MsFilesTest, OldAndFortifiedEntryPointsMapToo) {
    struct stat st;
    ASSERT_EQ(__xstat(1, "/MS/OPEN-R/MW/DATA/P/hello.txt", &st), 0) << strerror(errno);
    EXPECT_EQ(st.st_size, 5);
    ASSERT_EQ(__lxstat(1, "/ms/open-r/mw/data/p/HELLO.TXT", &st), 0) << strerror(errno);
    EXPECT_TRUE(S_ISREG(st.st_mode));
    int fd = __open_2("/ms/open-r/mw/data/p/hello.txt", O_RDONLY);
    ASSERT_GE(fd, 0) << strerror(errno);
    close(fd);
}

TEST_F(MsFilesTest, ScandirListsAStickFolder) {
    dirent** names = nullptr;
    int n = scandir("/ms/OPEN-R/mw/DATA/p", &names, nullptr, alphasort);
    ASSERT_GE(n, 0) << strerror(errno);
    std::set<std::string> listed;
    for (int i = 0; i < n; ++i) {
        listed.insert(names[i]->d_name);
        free(names[i]);
    }
    free(names);
    EXPECT_EQ(listed.count("HELLO.TXT"), 1u);
}

// What comes back is a robot path again, with the stick's own spelling, so that the program
// can open it in turn: realpath, glob (letters matched in either case, as on FAT), nftw and
// ftw; host paths pass through as they are.
TEST_F(MsFilesTest, RealpathGivesTheSticksOwnSpelling) {
    char* resolved = realpath("/ms/open-r/mw/data/p/../P/./hello.txt", nullptr);
    ASSERT_NE(resolved, nullptr) << strerror(errno);
    EXPECT_STREQ(resolved, "/MS/OPEN-R/MW/DATA/P/HELLO.TXT");
    free(resolved);
    char buffer[PATH_MAX];
    ASSERT_EQ(realpath("/MS/open-r", buffer), buffer);
    EXPECT_STREQ(buffer, "/MS/OPEN-R");
    char* named = canonicalize_file_name("/MS/OPEN-R/MW/DATA/p/HELLO.txt");
    ASSERT_NE(named, nullptr);
    EXPECT_STREQ(named, "/MS/OPEN-R/MW/DATA/P/HELLO.TXT");
    free(named);
    errno = 0;
    EXPECT_EQ(realpath("/MS/OPEN-R/NOPE", buffer), nullptr);
    EXPECT_EQ(errno, ENOENT);
    char* host = realpath((m_scratch / "outside.txt").c_str(), nullptr);
    ASSERT_NE(host, nullptr);
    EXPECT_EQ(fs::path(host), fs::canonical(m_scratch / "outside.txt"));
    free(host);
}

TEST_F(MsFilesTest, GlobMatchesStickNamesInEitherCase) {
    std::ofstream(m_data / "found.wav") << "w";
    std::ofstream(m_data / "LOST.WAV") << "w";
    glob_t g{};
    ASSERT_EQ(glob("/MS/OPEN-R/MW/DATA/P/*.WAV", 0, nullptr, &g), 0);
    std::vector<std::string> matches(g.gl_pathv, g.gl_pathv + g.gl_pathc);
    globfree(&g);
    std::sort(matches.begin(), matches.end());  // glob's own order follows the locale
    EXPECT_EQ(matches, (std::vector<std::string>{"/MS/OPEN-R/MW/DATA/P/LOST.WAV",
                                                 "/MS/OPEN-R/MW/DATA/P/found.wav"}));
    // A match opens in turn.
    std::ifstream in(matches[1]);
    EXPECT_TRUE(in.good());
    glob_t none{};
    EXPECT_EQ(glob("/MS/OPEN-R/MW/DATA/P/*.pcm", 0, nullptr, &none), GLOB_NOMATCH);
    globfree(&none);
    glob_t dirs{};
    ASSERT_EQ(glob("/MS/OPEN-R/MW/DATA/[ep]", 0, nullptr, &dirs), 0);
    std::vector<std::string> found(dirs.gl_pathv, dirs.gl_pathv + dirs.gl_pathc);
    globfree(&dirs);
    std::sort(found.begin(), found.end());
    EXPECT_EQ(found, (std::vector<std::string>{"/MS/OPEN-R/MW/DATA/E", "/MS/OPEN-R/MW/DATA/P"}));
}

std::map<std::string, int> g_walked;  // path -> FTW's base pointed at its last component

int RecordWalk(const char* path, const struct stat*, int, struct FTW* ftw) {
    const std::string p(path);
    g_walked[p] = p.compare(ftw->base, std::string::npos, fs::path(p).filename().string()) == 0;
    return 0;
}

int RecordFtw(const char* path, const struct stat*, int) {
    g_walked[path] = 1;
    return 0;
}

TEST_F(MsFilesTest, NftwAndFtwWalkTheStickUnderRobotPaths) {
    g_walked.clear();
    ASSERT_EQ(nftw("/ms/open-r/mw/data", RecordWalk, 8, FTW_PHYS), 0) << strerror(errno);
    EXPECT_EQ(g_walked, (std::map<std::string, int>{{"/ms/open-r/mw/data", 1},
                                                    {"/ms/open-r/mw/data/E", 1},
                                                    {"/ms/open-r/mw/data/P", 1},
                                                    {"/ms/open-r/mw/data/P/HELLO.TXT", 1}}));
    g_walked.clear();
    ASSERT_EQ(ftw("/MS/OPEN-R/MW/DATA/P/", RecordFtw, 8), 0);
    EXPECT_EQ(g_walked.count("/MS/OPEN-R/MW/DATA/P/HELLO.TXT"), 1u);
    EXPECT_EQ(g_walked.size(), 2u);
    errno = 0;
    EXPECT_EQ(nftw("/MS/NOPE", RecordWalk, 8, 0), -1);
    EXPECT_EQ(errno, ENOENT);
}

TEST_F(MsFilesTest, TheMappingCallAnswersEachCase) {
    char* host = nullptr;
    ASSERT_EQ(AperiosMapMsPath("/MS/OPEN-R/MW/DATA/P/hello.txt", 0, &host), 1);
    EXPECT_EQ(fs::path(host), m_data / "HELLO.TXT");
    free(host);
    EXPECT_EQ(AperiosMapMsPath("/work/file", 0, &host), 0);
    errno = 0;
    EXPECT_EQ(AperiosMapMsPath("/MS/NOPE/x", 1, &host), -1);
    EXPECT_EQ(errno, ENOENT);
}

}  // namespace
