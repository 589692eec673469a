// Tests the SDK root the build lays out in AIBO_SDK_ROOT: every tool and library is where
// Sony's Makefiles look for it, mkbin checks the .ocf and names the file and line of a bad
// one, the compiler wrappers take code written for gcc/g++ 3.3 that a strict C++17 compiler
// rejects, and the tree still works after being moved.
#include <dlfcn.h>
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;

const std::string SDK_ROOT = AIBO_SDK_ROOT;

struct RunResult {
    int exit_code;
    std::string output;  // stdout and stderr together
};

std::string Quote(const std::string& word) {
    std::string quoted = "'";
    for (char c : word) {
        if (c == '\'') {
            quoted += "'\\''";
        } else {
            quoted += c;
        }
    }
    return quoted + "'";
}

RunResult RunShell(const std::string& command) {
    RunResult result{-1, ""};
    FILE* pipe = popen((command + " 2>&1").c_str(), "r");
    if (pipe == nullptr) return result;
    char buffer[4096];
    size_t n;
    while ((n = fread(buffer, 1, sizeof buffer, pipe)) > 0) result.output.append(buffer, n);
    int status = pclose(pipe);
    result.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    return result;
}

std::string Slurp(const fs::path& path) {
    std::ifstream in(path, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

bool IsExecutableFile(const fs::path& path) {
    return fs::is_regular_file(path) && access(path.c_str(), X_OK) == 0;
}

// A fresh folder under the system's temporary folder, removed with everything in it.
class ScratchDir {
public:
    ScratchDir() {
        std::string pattern = (fs::temp_directory_path() / "sdk_root_test.XXXXXX").string();
        if (mkdtemp(pattern.data()) != nullptr) m_path = pattern;
    }
    ~ScratchDir() {
        std::error_code ignored;
        if (!m_path.empty()) fs::remove_all(m_path, ignored);
    }
    ScratchDir(const ScratchDir&) = delete;
    ScratchDir& operator=(const ScratchDir&) = delete;

    const fs::path& path() const { return m_path; }
    fs::path Write(const std::string& name, const std::string& text) const {
        fs::path file = m_path / name;
        std::ofstream(file) << text;
        return file;
    }

private:
    fs::path m_path;
};

std::string Tool(const std::string& name) { return SDK_ROOT + "/bin/mipsel-linux-" + name; }
std::string Mkbin() { return SDK_ROOT + "/OPEN_R/bin/mkbin"; }

// Code as teams wrote it for g++ 3.3: each line is an error for g++ -std=c++17.
const char* const GCC33_CODE = R"(
#include <OPENR/OObject.h>
#ifndef __OPENR_EMU__
#error the wrapper must define __OPENR_EMU__
#endif
struct JointPose { short pan; short tilt; int gain; };
static const JointPose kRest = { 70000, -2, 1.5 };  // narrowing in aggregate init
int table[] = { 1.5, 2.5 };                        // narrowing in array init
template <class T> struct Base { void Reset() {} };
template <class T> struct Derived : Base<T> {
    void Clear() { Reset(); }                      // call into a dependent base
};
int Continuation(void* msg) { return (int)msg; }   // pointer to int, as W3AIBO does
struct Led {};
struct Face { Led Led; };                          // member named like its type
int Use() { Derived<int> d; d.Clear(); return table[0] + kRest.gain; }
)";

TEST(SdkRoot, HasEveryToolWrapper) {
    for (const char* name : {"gcc", "g++", "c++", "cpp", "ld", "ar", "as", "nm", "ranlib", "strip",
                             "objcopy", "objdump"}) {
        EXPECT_TRUE(IsExecutableFile(Tool(name))) << Tool(name);
    }
}

TEST(SdkRoot, HasHeadersLibrariesToolsAndCMakeHelper) {
    fs::path root = SDK_ROOT;
    EXPECT_TRUE(fs::is_regular_file(root / "OPEN_R/include/OPENR/OObject.h"));
    EXPECT_TRUE(fs::is_regular_file(root / "OPEN_R/include/OPENR/core_macro.h"));
    EXPECT_TRUE(fs::is_directory(root / "OPEN_R/include/R4000"));
    for (const char* lib : {"libOPENR.so", "libObjectComm.so", "libaperios.so", "libantMCOOP.so",
                            "libERA201D1.so", "libInternet.so"}) {
        EXPECT_TRUE(fs::is_regular_file(root / "OPEN_R/lib" / lib)) << lib;
    }
    EXPECT_TRUE(IsExecutableFile(root / "OPEN_R/bin/mkbin"));
    EXPECT_TRUE(IsExecutableFile(root / "OPEN_R/bin/stubgen2"));
    EXPECT_TRUE(fs::is_regular_file(root / "cmake/OpenR.cmake"));
}

// Sony's sample Makefiles install objects with CP=$(OPENRSDK_ROOT)/OPEN_R/bin/gzcp.
TEST(SdkRoot, GzcpCopiesGzipped) {
    ScratchDir dir;
    fs::path src = dir.Write("x.bin", "object bytes");
    fs::path dst = dir.path() / "X.BIN";
    std::string gzcp = SDK_ROOT + "/OPEN_R/bin/gzcp";
    RunResult r = RunShell(Quote(gzcp) + " " + Quote(src.string()) + " " + Quote(dst.string()) +
                           " && gzip -dc " + Quote(dst.string()));
    EXPECT_EQ(r.exit_code, 0) << r.output;
    EXPECT_EQ(r.output, "object bytes");
    EXPECT_NE(RunShell(Quote(gzcp) + " only-one-argument").exit_code, 0);
}

TEST(Mkbin, RejectsMalformedOcfWithFileAndLine) {
    ScratchDir dir;
    fs::path ocf = dir.Write("bad.ocf",
                             "# the TLB field is there, the mode is missing\n"
                             "object helloWorld 3072 16384 128 cache tlb\n");
    RunResult r = RunShell(Quote(Mkbin()) + " -p " + Quote(SDK_ROOT) + " -o " +
                           Quote((dir.path() / "bad.bin").string()) + " " + Quote(ocf.string()));
    EXPECT_EQ(r.exit_code, 1) << r.output;
    EXPECT_NE(r.output.find("bad.ocf:2: error:"), std::string::npos) << r.output;
    EXPECT_FALSE(fs::exists(dir.path() / "bad.bin"));
}

TEST(Mkbin, RejectsBadFieldValueOnItsLine) {
    ScratchDir dir;
    fs::path ocf = dir.Write("prio.ocf", "object helloWorld 3072 16384 high cache tlb user\n");
    RunResult r = RunShell(Quote(Mkbin()) + " --ocf-name " + Quote(ocf.string()));
    EXPECT_EQ(r.exit_code, 1);
    EXPECT_NE(r.output.find("prio.ocf:1: error: PRIO"), std::string::npos) << r.output;
}

TEST(Mkbin, LinksAnObjectThatLoadsAndExportsItsOcfName) {
    ScratchDir dir;
    // fopen stays libc's own call (libaperios defines it for the whole process, not mkbin);
    // --no-undefined proves every call the object makes has a definition.
    dir.Write("Probe.cc",
              "#include <stdio.h>\n"
              "extern \"C\" int ProbeOpen() { FILE* f = fopen(\"/MS/OPEN-R/x\", \"r\");"
              " return f != 0; }\n");
    dir.Write("probe.ocf", "object probeObject 3072 16384 128 cache tlb user\n");
    std::string cd = "cd " + Quote(dir.path().string()) + " && ";
    RunResult cc = RunShell(cd + Quote(Tool("g++")) + " -O2 -g -c Probe.cc -o Probe.o");
    ASSERT_EQ(cc.exit_code, 0) << cc.output;
    RunResult link = RunShell(cd + Quote(Mkbin()) + " -v -p " + Quote(SDK_ROOT) +
                              " -o probe.bin Probe.o probe.ocf -lObjectComm -lOPENR");
    ASSERT_EQ(link.exit_code, 0) << link.output;
    EXPECT_NE(link.output.find("--no-undefined"), std::string::npos) << link.output;
    EXPECT_EQ(link.output.find("--wrap="), std::string::npos) << link.output;

    void* handle = dlopen((dir.path() / "probe.bin").c_str(), RTLD_NOW | RTLD_LOCAL);
    ASSERT_NE(handle, nullptr) << dlerror();
    auto* name = static_cast<const char*>(dlsym(handle, "aibo_ocf_name"));
    ASSERT_NE(name, nullptr);
    EXPECT_STREQ(name, "probeObject");
    dlclose(handle);
}

TEST(Mkbin, SkipsSonyOnlyLibrariesItDoesNotHave) {
    ScratchDir dir;
    dir.Write("Empty.cc", "int empty_object_marker = 1;\n");
    dir.Write("empty.ocf", "object empty 3072 16384 128 cache tlb user\n");
    std::string cd = "cd " + Quote(dir.path().string()) + " && ";
    ASSERT_EQ(RunShell(cd + Quote(Tool("g++")) + " -c Empty.cc -o Empty.o").exit_code, 0);
    RunResult link = RunShell(cd + Quote(Mkbin()) +
                              " -o empty.bin Empty.o empty.ocf"
                              " -lObjectComm -lOPENR -lInternet -lantMCOOP -lERA201D1 -lapsys");
    EXPECT_EQ(link.exit_code, 0) << link.output;
    EXPECT_NE(link.output.find("libapsys is not provided"), std::string::npos) << link.output;
    // The network's libraries are this SDK's own now.
    EXPECT_EQ(link.output.find("libInternet is not provided"), std::string::npos) << link.output;
    EXPECT_EQ(link.output.find("libERA201D1 is not provided"), std::string::npos) << link.output;
}

// Frameworks ship prebuilt MIPS libraries (Tekkotsu's aperios/lib: libjpeg, libpng, libxml2,
// zlib, libregex); mkbin links the host's in their place, or nothing where the host has none
// (glibc has regex), and says which.
TEST(Mkbin, LinksTheHostsLibrariesForAFrameworksMipsOnes) {
    ScratchDir dir;
    dir.Write("Empty.cc", "int empty_object_marker = 1;\n");
    dir.Write("empty.ocf", "object empty 3072 16384 128 cache tlb user\n");
    // An archive whose member is a MIPS ELF object (e_machine 8 at byte 18).
    std::string elf(64, '\0');
    elf[0] = 0x7f, elf[1] = 'E', elf[2] = 'L', elf[3] = 'F', elf[4] = 1, elf[5] = 1, elf[6] = 1;
    elf[16] = 1, elf[18] = 8;
    dir.Write("m.o", elf);
    std::string cd = "cd " + Quote(dir.path().string()) + " && ";
    ASSERT_EQ(RunShell(cd + "mkdir mips && ar rc mips/libz.a m.o && cp mips/libz.a mips/libregexx.a")
                  .exit_code,
              0);
    ASSERT_EQ(RunShell(cd + Quote(Tool("g++")) + " -c Empty.cc -o Empty.o").exit_code, 0);
    RunResult link = RunShell(cd + Quote(Mkbin()) +
                              " -o empty.bin Empty.o empty.ocf -Lmips -lz -lregexx -lObjectComm -lOPENR");
    EXPECT_EQ(link.exit_code, 0) << link.output;
    EXPECT_NE(link.output.find("mips/libz.a is MIPS code; the host's libz is linked instead ("),
              std::string::npos)
        << link.output;
    EXPECT_NE(link.output.find("mips/libregexx.a is MIPS code and the host has no libregexx; "
                               "not linked"),
              std::string::npos)
        << link.output;
}

TEST(CompilerWrapper, AcceptsGcc33CodeThatStrictCxx17Rejects) {
    ScratchDir dir;
    fs::path source = dir.Write("Old.cc", GCC33_CODE);
    std::string sdk_includes = " -I" + Quote(SDK_ROOT + "/OPEN_R/include/R4000") + " -I" +
                               Quote(SDK_ROOT + "/OPEN_R/include");
    RunResult strict = RunShell(Quote(AIBO_HOST_CXX) + " -std=c++17 -D__OPENR_EMU__ -fsyntax-only" +
                                sdk_includes + " " + Quote(source.string()));
    EXPECT_NE(strict.exit_code, 0) << "the snippet no longer shows anything";
    RunResult wrapped = RunShell(Quote(Tool("g++")) + " -O2 -c " + Quote(source.string()) + " -o " +
                                 Quote((dir.path() / "Old.o").string()));
    EXPECT_EQ(wrapped.exit_code, 0) << wrapped.output;
}

TEST(CompilerWrapper, DefaultsToCxx98AndLetsTheCallersStdWin) {
    ScratchDir dir;
    fs::path source = dir.Write("Std.cc",
                                "#if __cplusplus >= 201103L && !defined(WANT_MODERN)\n"
                                "#error robot code defaults to C++98\n"
                                "#endif\n"
                                "#if defined(WANT_MODERN) && __cplusplus < 201703L\n"
                                "#error the caller asked for C++17\n"
                                "#endif\n");
    std::string compile = Quote(Tool("g++")) + " -fsyntax-only " + Quote(source.string());
    RunResult old_default = RunShell(compile);
    EXPECT_EQ(old_default.exit_code, 0) << old_default.output;
    RunResult modern = RunShell(compile + " -std=c++17 -DWANT_MODERN");
    EXPECT_EQ(modern.exit_code, 0) << modern.output;
}

TEST(CompilerWrapper, CAcceptsGnu89Code) {
    ScratchDir dir;
    // A K&R definition and a call with no prototype, as old C code has them.
    fs::path source = dir.Write("old.c",
                                "int add(a, b) int a; int b; { return a + b; }\n"
                                "int use(void) { return add(1, 2) + undeclared(3); }\n");
    RunResult r = RunShell(Quote(Tool("gcc")) + " -c " + Quote(source.string()) + " -o " +
                           Quote((dir.path() / "old.o").string()));
    EXPECT_EQ(r.exit_code, 0) << r.output;
}

// g++ 3.3's <iostream> brought the C library along: W3AIBO calls malloc and fopen, other
// code sin, fabs and M_PI, with nothing else included.
TEST(CompilerWrapper, IostreamBringsTheCLibraryAlongAsGcc33s) {
    ScratchDir dir;
    fs::path source = dir.Write("Along.cc",
                                "#include <iostream>\n"
                                "int Along(const char* path) {\n"
                                "    char* buf = (char*)malloc(16);\n"
                                "    strcpy(buf, \"x\");\n"
                                "    FILE* f = fopen(path, \"r\");\n"
                                "    if (f) fclose(f);\n"
                                "    printf(\"%f\\n\", sin(M_PI) + fabs(-1.0) + atoi(buf));\n"
                                "    free(buf);\n"
                                "    return abs(-3) + (int)floor(2.5) + (int)strlen(\"ab\");\n"
                                "}\n");
    RunResult cc = RunShell(Quote(Tool("g++")) + " -c " + Quote(source.string()) + " -o " +
                            Quote((dir.path() / "Along.o").string()));
    EXPECT_EQ(cc.exit_code, 0) << cc.output;
}

// g++ 3.3's <cmath> removed newlib's C99 classification macros and gave nothing for them, so
// code of the era defined its own (Tekkotsu's signbit); after <math.h> alone they were macros.
// g++ 12 in C++98 mode has std:: templates of those names, with which such a definition is
// ambiguous. With -std=c++11 the host's std::isnan is there.
TEST(CompilerWrapper, TheC99ClassificationNamesAreWhatGcc33sWere) {
    ScratchDir dir;
    fs::path own = dir.Write("Own.cc",
                             "#include <math.h>\n"
                             "#include <cmath>\n"
                             "using namespace std;\n"
                             "template<typename T> static inline int signbit(T x) { return x<0; }\n"
                             "int Own(float a, double b) { return signbit(a) + signbit(b); }\n");
    RunResult host = RunShell(Quote(AIBO_HOST_CXX) + " -std=gnu++98 -fsyntax-only " +
                              Quote(own.string()));
    EXPECT_NE(host.exit_code, 0) << "the snippet no longer shows anything";
    EXPECT_NE(host.output.find("ambiguous"), std::string::npos) << host.output;
    RunResult wrapped = RunShell(Quote(Tool("g++")) + " -c " + Quote(own.string()) + " -o " +
                                 Quote((dir.path() / "Own.o").string()));
    EXPECT_EQ(wrapped.exit_code, 0) << wrapped.output;
    // After <math.h> alone, newlib's macros.
    fs::path macros = dir.Write("Macros.cc",
                                "#include <math.h>\n"
                                "int Macros(double x, float y) {\n"
                                "    return isnan(x) + signbit(y) + isinf(x) + isfinite(y) +\n"
                                "           isless(x, 1.0) + (fpclassify(x) == FP_ZERO);\n"
                                "}\n");
    RunResult with_macros = RunShell(Quote(Tool("g++")) + " -c " + Quote(macros.string()) +
                                     " -o " + Quote((dir.path() / "Macros.o").string()));
    EXPECT_EQ(with_macros.exit_code, 0) << with_macros.output;
    // Modern code asks for the modern library and gets it.
    fs::path modern = dir.Write("Modern.cc",
                                "#include <cmath>\n"
                                "bool Modern(double x) { return std::isnan(x) || std::signbit(x); }\n");
    RunResult cxx11 = RunShell(Quote(Tool("g++")) + " -std=c++11 -c " + Quote(modern.string()) +
                               " -o " + Quote((dir.path() / "Modern.o").string()));
    EXPECT_EQ(cxx11.exit_code, 0) << cxx11.output;
}

// libjpeg 6b had no memory destination; Sony's W3AIBO brings its own jpeg_mem_dest, with
// another signature than the one the host's libjpeg-turbo declares. Through the SDK the
// host's libjpeg looks as 6b did. Skipped where the host has no libjpeg headers.
TEST(CompilerWrapper, LibjpegLooksAsSixBDidSoAProgramsOwnMemoryDestinationCompiles) {
    if (!fs::exists("/usr/include/jpeglib.h")) GTEST_SKIP() << "no libjpeg headers on this host";
    ScratchDir dir;
    // C, as W3AIBO's jpeg_mem_dest.c is (in C++ the other signature would be an overload).
    fs::path source = dir.Write("dest.c",
                                "#include <stdio.h>\n"
                                "#include <jpeglib.h>\n"
                                "/* As W3AIBO's jpeg_mem_dest.c: into a buffer of a fixed size. */\n"
                                "void jpeg_mem_dest(j_compress_ptr cinfo, JOCTET* buf, int size, int* used)\n"
                                "{ (void)cinfo; (void)buf; *used = size; }\n");
    RunResult host = RunShell("cc -fsyntax-only " + Quote(source.string()));
    EXPECT_NE(host.exit_code, 0) << "the snippet no longer shows anything";
    EXPECT_NE(host.output.find("conflicting types"), std::string::npos) << host.output;
    RunResult wrapped = RunShell(Quote(Tool("gcc")) + " -c " + Quote(source.string()) + " -o " +
                                 Quote((dir.path() / "dest.o").string()));
    EXPECT_EQ(wrapped.exit_code, 0) << wrapped.output;
}

// Robot code keeps its frame pointers at any -O, so that a framework's own stack walker
// (Tekkotsu's StackTrace follows them on x86) can follow its frames.
TEST(CompilerWrapper, RobotCodeKeepsItsFramePointers) {
    ScratchDir dir;
    fs::path source = dir.Write("Frames.cc",
                                "int Leaf(int x);\n"
                                "int Frames(int x) { return Leaf(x) + Leaf(x + 1); }\n");
    const fs::path assembly = dir.path() / "Frames.s";
    RunResult cc = RunShell(Quote(Tool("g++")) + " -O2 -S " + Quote(source.string()) + " -o " +
                            Quote(assembly.string()));
    ASSERT_EQ(cc.exit_code, 0) << cc.output;
    const std::string text = Slurp(assembly);
    EXPECT_NE(text.find("movq\t%rsp, %rbp"), std::string::npos) << text;
    // The host compiler alone drops them at -O2: the check can fail.
    RunResult host = RunShell(Quote(AIBO_HOST_CXX) + " -O2 -S " + Quote(source.string()) + " -o " +
                              Quote((dir.path() / "host.s").string()));
    ASSERT_EQ(host.exit_code, 0) << host.output;
    EXPECT_EQ(Slurp(dir.path() / "host.s").find("movq\t%rsp, %rbp"), std::string::npos);
}

// So did its containers: Sony's W3AIBO calls malloc and fopen with only <list> (and Sony's
// headers) included.
TEST(CompilerWrapper, ContainersBringTheCLibraryAlongAsGcc33s) {
    ScratchDir dir;
    fs::path source = dir.Write("Listed.cc",
                                "#include <list>\n"
                                "#include <OPENR/OSyslog.h>\n"
                                "int Listed(const char* path) {\n"
                                "    std::list<int> l;\n"
                                "    char* buf = (char*)malloc(16);\n"
                                "    FILE* f = fopen(path, \"w\");\n"
                                "    if (f) fclose(f);\n"
                                "    memset(buf, 0, 16);\n"
                                "    free(buf);\n"
                                "    return (int)l.size() + INT_MAX / INT_MAX;\n"
                                "}\n");
    RunResult cc = RunShell(Quote(Tool("g++")) + " -c " + Quote(source.string()) + " -o " +
                            Quote((dir.path() / "Listed.o").string()));
    EXPECT_EQ(cc.exit_code, 0) << cc.output;
}

// size_t was 32 bits on the robot: the calls that take a size_t* take an unsigned int* as
// Tekkotsu passes it, and a size_t* or a NULL still compile as before.
TEST(CompilerWrapper, SizeCallsTakeThirtyTwoBitSizes) {
    ScratchDir dir;
    fs::path source = dir.Write("Sizes.cc",
                                "#include <MCOOP.h>\n"
                                "#include <OPENR/OPENRAPI.h>\n"
                                "int Sizes(RID rbox, char* buf) {\n"
                                "    unsigned int page, free_size, got, design_size;\n"
                                "    size_t wide;\n"
                                "    ODesignDataID id;\n"
                                "    byte* data;\n"
                                "    GetPageSize(&page);\n"
                                "    GetPageSize(&wide);\n"
                                "    GetPageSize(NULL);\n"
                                "    GetFreeMemorySize(&free_size);\n"
                                "    Receive(rbox, buf, 8, &got, NULL);\n"
                                "    Receive(rbox, buf, 8, &wide);\n"
                                "    Receive(rbox, buf, 8, NULL, NULL);\n"
                                "    Receive(rbox, buf, 8, (RelativeTime*)NULL);\n"
                                "    OPENR::FindDesignData(\"X\", &id, &data, &design_size);\n"
                                "    OPENR::FindDesignData(\"X\", &id, &data, &wide);\n"
                                "    return (int)(page + free_size + got + design_size);\n"
                                "}\n");
    RunResult cc = RunShell(Quote(Tool("g++")) + " -Werror -fsyntax-only " + Quote(source.string()));
    EXPECT_EQ(cc.exit_code, 0) << cc.output;
}

TEST(CompilerWrapper, HasGcc33sBackwardHeaders) {
    ScratchDir dir;
    fs::path source = dir.Write("Backward.cc",
                                "#include <iostream.h>\n"
                                "#include <vector.h>\n"
                                "#include <multiset.h>\n"
                                "#include <map.h>\n"
                                "#include <list.h>\n"
                                "#include <fstream.h>\n"
                                "#include <algo.h>\n"
                                "#include <stream.h>\n"
                                "int Backward() {\n"
                                "    vector<int> v(3, 1);\n"
                                "    multiset<int> s(v.begin(), v.end());\n"
                                "    map<int, list<int> > m;\n"
                                "    ifstream in(\"/dev/null\");\n"
                                "    cout << s.size() << endl;\n"
                                "    return max((int)s.size(), (int)m.size());\n"
                                "}\n");
    RunResult cc = RunShell(Quote(Tool("g++")) + " -fsyntax-only " + Quote(source.string()));
    EXPECT_EQ(cc.exit_code, 0) << cc.output;
    // Our own code never sees them: the folder is on the wrappers' include path only.
    RunResult host = RunShell("g++ -fsyntax-only -I" + Quote(SDK_ROOT + "/OPEN_R/include") + " " +
                              Quote(source.string()));
    EXPECT_NE(host.exit_code, 0) << host.output;
}

// newlib, the robot's C library, spelled the case-insensitive comparisons the DOS way and
// had <sys/syslimits.h>; C code gets C99's <complex.h> still.
TEST(CompilerWrapper, HasNewlibsStringMacrosAndSyslimits) {
    ScratchDir dir;
    const char* code =
        "#include <string.h>\n"
        "#include <sys/syslimits.h>\n"
        "int Compare(const char* a, const char* b) {\n"
        "    char path[PATH_MAX + NAME_MAX];\n"
        "    path[0] = 0;\n"
        "    return stricmp(a, b) + strnicmp(a, b, 2) + strcmpi(a, b) + strncmpi(a, b, 1) +\n"
        "           (int)sizeof path;\n"
        "}\n";
    for (const char* tool : {"g++", "gcc"}) {
        SCOPED_TRACE(tool);
        fs::path source = dir.Write(std::string("Newlib.") + (tool[1] == '+' ? "cc" : "c"), code);
        RunResult cc = RunShell(Quote(Tool(tool)) + " -Werror=implicit-function-declaration "
                                "-fsyntax-only " + Quote(source.string()));
        EXPECT_EQ(cc.exit_code, 0) << cc.output;
    }
    fs::path c99 = dir.Write("Complex.c",
                             "#include <complex.h>\n"
                             "double Norm(double complex z) { return cabs(z); }\n");
    RunResult cc = RunShell(Quote(Tool("gcc")) + " -fsyntax-only " + Quote(c99.string()));
    EXPECT_EQ(cc.exit_code, 0) << cc.output;
    fs::path run = dir.Write("Stricmp.cc",
                             "#include <string.h>\n"
                             "int main() { return stricmp(\"OPEN-R\", \"open-r\") == 0 &&\n"
                             "                    strnicmp(\"MSx\", \"msY\", 2) == 0 ? 0 : 1; }\n");
    fs::path exe = dir.path() / "stricmp";
    RunResult link = RunShell(Quote(Tool("g++")) + " " + Quote(run.string()) + " -o " +
                              Quote(exe.string()) + " && " + Quote(exe.string()));
    EXPECT_EQ(link.exit_code, 0) << link.output;
}

// Sony's Crash calls asm("mfc0 $2, $12"): the host cannot assemble it, and the wrapper says
// which file holds it instead of leaving only the assembler's complaint.
TEST(CompilerWrapper, NamesTheFileThatHoldsMipsAssembly) {
    ScratchDir dir;
    fs::path source = dir.Write("Coprocessor.cc",
                                "void UseCoprocessor() { asm(\"mfc0 $2, $12\"); }\n");
    RunResult cc = RunShell("cd " + Quote(dir.path().string()) + " && " + Quote(Tool("g++")) +
                            " -O2 -c Coprocessor.cc -o Coprocessor.o");
    EXPECT_NE(cc.exit_code, 0) << cc.output;
    EXPECT_NE(cc.output.find("Coprocessor.cc: error: this file holds MIPS assembly"),
              std::string::npos)
        << cc.output;
    EXPECT_FALSE(fs::exists(dir.path() / "Coprocessor.o"));
    // Other failures keep the compiler's own word, and no such sentence.
    fs::path broken = dir.Write("Broken.cc", "int Broken() { return undeclared; }\n");
    RunResult bad = RunShell(Quote(Tool("g++")) + " -c " + Quote(broken.string()) + " -o " +
                             Quote((dir.path() / "Broken.o").string()));
    EXPECT_NE(bad.exit_code, 0);
    EXPECT_NE(bad.output.find("undeclared"), std::string::npos) << bad.output;
    EXPECT_EQ(bad.output.find("MIPS assembly"), std::string::npos) << bad.output;
}

TEST(SdkRoot, WorksAfterBeingMovedOrCalledThroughALink) {
    ScratchDir dir;
    fs::path moved = dir.path() / "moved sdk";
    RunResult copy = RunShell("cp -R " + Quote(SDK_ROOT) + " " + Quote(moved.string()));
    ASSERT_EQ(copy.exit_code, 0) << copy.output;
    // A header only the moved tree has proves the wrapper searches its own root.
    std::ofstream(moved / "OPEN_R/include/moved_marker.h") << "int moved_marker;\n";
    fs::path source = dir.Write("Moved.cc",
                                "#include <moved_marker.h>\n"
                                "#include <OPENR/OObject.h>\n");
    RunResult cc = RunShell(Quote((moved / "bin/mipsel-linux-g++").string()) + " -fsyntax-only " +
                            Quote(source.string()));
    EXPECT_EQ(cc.exit_code, 0) << cc.output;

    fs::path link = dir.path() / "g++";
    fs::create_symlink(moved / "bin/mipsel-linux-g++", link);
    RunResult linked = RunShell(Quote(link.string()) + " -fsyntax-only " + Quote(source.string()));
    EXPECT_EQ(linked.exit_code, 0) << linked.output;

    RunResult mkbin =
        RunShell(Quote((moved / "OPEN_R/bin/mkbin").string()) + " -n -o x.bin " +
                 Quote(dir.Write("x.ocf", "object x 3K 16K 128 cache tlb user\n").string()));
    EXPECT_EQ(mkbin.exit_code, 0) << mkbin.output;
    EXPECT_NE(mkbin.output.find("moved sdk/OPEN_R/lib"), std::string::npos) << mkbin.output;
}

}  // namespace
