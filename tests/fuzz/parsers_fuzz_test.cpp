// Runs the parsers' fuzz entry point (parsers_fuzz_entry.h) under g++, where libFuzzer is not
// available: each parser gets mutations of the files the project ships (field, match, scene,
// scenarios, colour table, CMOS profile, the samples' CONF files and stub.cfg) and of the
// hostile values that once got through (1e308, nan, a newline in a name), and random bytes.
// Nothing may crash, every error must name its file, and every parser must both accept and
// refuse some inputs. AIBO_FUZZ_RUNS sets the mutations per parser (default 2000).
#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <random>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "fuzz/parsers_fuzz_entry.h"

namespace {

using fuzz_test::Parser;

std::string Read(const std::string& relative) {
    std::ifstream in(std::string(AIBO_SOURCE_DIR) + "/" + relative, std::ios::binary);
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
}

std::vector<std::string> Seeds(Parser parser) {
    switch (parser) {
        case Parser::FIELD:
            return {Read("data/world/field_2004.world"), "tick_s = 0.004\nfield_length = 3000\n"};
        case Parser::MATCH:
            return {Read("data/matches/demo_2v2.match"),
                    "world seed=1 duration=5\nrobot name=a team=red ms=x start=-1000,0,0\n"};
        case Parser::SUMMARY:
            return {"ticks 2500\nvirtual_s 20\nscore red 1 blue 0\ngoal 1.5 red\n"
                    "robot red1 touches 3 distance_mm 640\n"};
        case Parser::JSON:
            return {R"({"cmd":"place_robot","id":1,"x":500,"y":-300,"heading":1.0})",
                    R"({"type":"snapshot","tick":3,"robots":[{"id":1,"x":0.5e3}],"ok":[true,null]})"};
        case Parser::OBJECT_CFG:
            return {Read("sample_robots/PingPong/MS/OPEN-R/MW/CONF/OBJECT.CFG"),
                    "[ERS-210]\n/MS/OPEN-R/MW/OBJS/A.BIN\n[ERS-220]\n/MS/B.BIN\n"};
        case Parser::CONNECT_CFG:
            return {Read("sample_robots/PingPong/MS/OPEN-R/MW/CONF/CONNECT.CFG")};
        case Parser::DESIGN_DB:
            return {"CRASH_MODE /MS/OPEN-R/MW/DATA/P/MODE.TXT\n[ERS-210]\nX /MS/Y\n"};
        case Parser::STUB_CFG:
            return {Read("sample_robots/PingPong/Pinger/stub.cfg"),
                    Read("tests/integration/robots/Crasher/stub.cfg")};
        case Parser::SCENE:
            // The field record, relative to the shipped scene, made absolute: the fuzz
            // input's file name is not the scene's.
            return {std::regex_replace(Read("data/scenes/field_2004.scene"),
                                       std::regex("field \\.\\./world/"),
                                       "field " + std::string(AIBO_SOURCE_DIR) + "/data/world/")};
        case Parser::SCENARIO:
            return {Read("data/scenarios/match_2v2.scenario"),
                    Read("data/scenarios/ball_track.scenario")};
        case Parser::CDT:
            return {Read("data/camera/field_colours.cdt")};
        case Parser::CMOS_PROFILE:
            return {Read("data/camera/ers210_default.profile")};
        case Parser::COUNT:
            break;
    }
    return {};
}

// Values that once reached the world or the renderer, spliced in anywhere.
const char* const HOSTILE[] = {"1e308", "nan", "-inf", "1e300", "99999", "\n", "=", ",", "#",
                               "0x1234", "-1", "\r\n", "\"", "{", "]", "\\u0000", "red1\nx"};

std::string Mutate(std::string text, std::mt19937& random) {
    const int mutations = 1 + static_cast<int>(random() % 4);
    for (int i = 0; i < mutations; ++i) {
        const size_t at = text.empty() ? 0 : random() % (text.size() + 1);
        switch (random() % 5) {
            case 0:
                if (!text.empty() && at < text.size()) {
                    text[at] = static_cast<char>(text[at] ^ (1 << (random() % 8)));
                }
                break;
            case 1:
                text.insert(at, HOSTILE[random() % (sizeof(HOSTILE) / sizeof(HOSTILE[0]))]);
                break;
            case 2:
                text.resize(at);
                break;
            case 3: {
                // A line repeated: names and keys given twice.
                const size_t start = text.rfind('\n', at == 0 ? 0 : at - 1);
                const size_t from = start == std::string::npos ? 0 : start + 1;
                const size_t end = text.find('\n', from);
                const std::string line =
                    text.substr(from, end == std::string::npos ? std::string::npos : end - from + 1);
                text.insert(from, line);
                break;
            }
            case 4:
                if (!text.empty() && at < text.size()) text.erase(at, 1 + random() % 8);
                break;
        }
    }
    return text;
}

int Runs() {
    const char* runs = std::getenv("AIBO_FUZZ_RUNS");
    return runs != nullptr ? std::atoi(runs) : 2000;
}

bool RunOnce(Parser parser, const std::string& text) {
    std::string input(1, static_cast<char>(parser));
    input += text;
    return fuzz_test::FuzzParsersOnce(reinterpret_cast<const uint8_t*>(input.data()), input.size());
}

TEST(ParsersFuzz, EverySeedIsAccepted) {
    for (int p = 0; p < static_cast<int>(Parser::COUNT); ++p) {
        for (const std::string& seed : Seeds(static_cast<Parser>(p))) {
            EXPECT_FALSE(seed.empty()) << "parser " << p;
            EXPECT_TRUE(RunOnce(static_cast<Parser>(p), seed)) << "parser " << p << ":\n" << seed;
        }
    }
}

TEST(ParsersFuzz, MutationsOfTheShippedFilesParseOrFailCleanly) {
    std::mt19937 random(20261221);
    const int runs = Runs();
    for (int p = 0; p < static_cast<int>(Parser::COUNT); ++p) {
        SCOPED_TRACE(p);
        const std::vector<std::string> seeds = Seeds(static_cast<Parser>(p));
        int accepted = 0;
        for (int run = 0; run < runs; ++run) {
            accepted += RunOnce(static_cast<Parser>(p), Mutate(seeds[run % seeds.size()], random));
        }
        // Some mutations are harmless (a comment, a space) and most are not.
        EXPECT_GT(accepted, 0);
        EXPECT_LT(accepted, runs);
    }
}

TEST(ParsersFuzz, RandomBytesFailCleanly) {
    std::mt19937 random(15);
    for (int run = 0; run < 3000; ++run) {
        std::vector<uint8_t> input(random() % 300);
        for (uint8_t& byte : input) byte = static_cast<uint8_t>(random());
        fuzz_test::FuzzParsersOnce(input.data(), input.size());
    }
}

}  // namespace
