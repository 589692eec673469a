// Tests Sony's header graph against the SDK root (openr_emu/include as copied
// to build/sdk/OPEN_R/include): for every header of Sony's SDK listed in
// sony_headers.txt, that the header exists and that including it alone makes
// visible every identifier Sony's made visible (GetSystemTime and
// NewSharedMemoryRegion through OPENR/OObject.h, say), compiled as robot code
// is, with the root's mipsel-linux-g++; and that the identifiers the list
// marks as not provided yet are indeed not, so the marks stay true.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;

struct HeaderFacts {
    std::string header;
    std::vector<std::string> visible;
    std::set<std::string> not_yet;
};

std::vector<HeaderFacts> ReadList(const std::string& path) {
    std::vector<HeaderFacts> list;
    std::ifstream in(path);
    std::string line;
    while (std::getline(in, line)) {
        if (line.empty() || line[0] == '#') continue;
        size_t colon = line.find(':');
        if (colon == std::string::npos) continue;
        HeaderFacts facts;
        facts.header = line.substr(0, colon);
        std::istringstream words(line.substr(colon + 1));
        std::string word;
        while (words >> word) {
            if (word[0] == '!') {
                facts.not_yet.insert(word.substr(1));
                word = word.substr(1);
            }
            facts.visible.push_back(word);
        }
        list.push_back(std::move(facts));
    }
    return list;
}

std::string Run(const std::string& command) {
    std::string output;
    FILE* pipe = popen((command + " 2>&1").c_str(), "r");
    if (pipe == nullptr) return "popen failed";
    char buf[4096];
    size_t n;
    while ((n = fread(buf, 1, sizeof buf, pipe)) > 0) output.append(buf, n);
    pclose(pipe);
    return output;
}

// Compiles one check per identifier (a macro, or a using-declaration in a namespace of
// its own) after the header; returns the identifiers whose line the compiler rejected.
std::set<std::string> NotVisible(const HeaderFacts& facts, const fs::path& dir) {
    fs::path source = dir / "check.cc";
    std::map<int, std::string> line_of;
    {
        std::ofstream out(source);
        out << "#include <" << facts.header << ">\n";
        int line = 1;
        for (size_t i = 0; i < facts.visible.size(); ++i) {
            const std::string& name = facts.visible[i];
            std::string bare = name.substr(name.rfind(':') == std::string::npos
                                               ? 0
                                               : name.rfind(':') + 1);
            out << "#ifndef " << bare << "\n";
            out << "namespace aibo_check_" << i << " { using ::" << name << "; }\n";
            out << "#endif\n";
            line_of[line + 2] = name;
            line += 3;
        }
    }
    std::string output = Run(std::string(AIBO_SDK_ROOT) +
                             "/bin/mipsel-linux-g++ -fsyntax-only -fmax-errors=0 -I" +
                             dir.string() + " " + source.string());
    std::set<std::string> missing;
    std::regex error(R"(check\.cc:(\d+):\d+: error)");
    for (std::sregex_iterator it(output.begin(), output.end(), error), end; it != end; ++it) {
        auto found = line_of.find(std::stoi((*it)[1]));
        if (found != line_of.end()) missing.insert(found->second);
    }
    if (output.find("fatal error") != std::string::npos) missing.insert("<" + output + ">");
    return missing;
}

TEST(SonyHeaders, EveryHeaderMakesVisibleWhatSonysDid) {
    std::vector<HeaderFacts> list = ReadList(SONY_HEADERS_LIST);
    ASSERT_GT(list.size(), 90u);
    fs::path dir = fs::temp_directory_path() / ("sony_headers_test." + std::to_string(getpid()));
    fs::create_directories(dir);
    // core_macro.h includes the entry.h stubgen2 writes next to each object.
    std::ofstream(dir / "entry.h") << "\n";
    size_t checked = 0;
    for (const HeaderFacts& facts : list) {
        SCOPED_TRACE(facts.header);
        EXPECT_TRUE(fs::exists(fs::path(AIBO_SDK_ROOT) / "OPEN_R/include" / facts.header));
        std::set<std::string> missing = NotVisible(facts, dir);
        for (const std::string& name : facts.visible) {
            bool is_missing = missing.count(name) != 0;
            bool marked = facts.not_yet.count(name) != 0;
            EXPECT_EQ(is_missing, marked)
                << name << (marked ? " is visible now: drop its ! in sony_headers.txt"
                                   : " is not visible");
            ++checked;
        }
        for (const std::string& name : missing) {
            if (name.front() == '<') ADD_FAILURE() << "the header does not compile: " << name;
        }
    }
    EXPECT_GT(checked, 10000u);
    fs::remove_all(dir);
}

}  // namespace
