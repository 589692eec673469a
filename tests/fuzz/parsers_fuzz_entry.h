// The fuzz entry point for every parser that reads a file: the field file, the match file and
// the world's summary, the monitor's JSON (its WebSocket commands and recording lines),
// OBJECT.CFG, CONNECT.CFG, DESIGNDB.CFG, stub.cfg, the camera's scene, scenario, colour table
// and CMOS profile. The input's first byte picks the parser, the rest is the text. Shared by
// the libFuzzer target (clang builds) and the seeded GoogleTest that runs it under g++.
//
// What must hold for any text: no crash, no exception but the parser's documented one, an
// error that names the file (and a line where the parser has one), and for the world's field
// file and the match file what the world then relies on: a spec that loads dumps back the
// same, and every robot start of a match file that parses is a place the world accepts.
// (The world's socket protocol has its own target, world_codec_fuzz.)
#pragma once

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <string_view>

#include "aperios/config.h"
#include "camera/cdt_file.h"
#include "camera/cmos.h"
#include "camera/scene.h"
#include "stubgen.h"
#include "world/field.h"
#include "world/input_check.h"
#include "world/match.h"
#include "world/monitor.h"
#include "world/step.h"

namespace fuzz_test {

// The parsers, in the order the first byte picks them.
enum class Parser : int {
    FIELD,
    MATCH,
    SUMMARY,
    JSON,
    OBJECT_CFG,
    CONNECT_CFG,
    DESIGN_DB,
    STUB_CFG,
    SCENE,
    SCENARIO,
    CDT,
    CMOS_PROFILE,
    COUNT,
};

inline void FuzzCheck(bool condition, const char* what) {
    if (!condition) {
        std::fprintf(stderr, "parsers fuzz: %s\n", what);
        std::abort();
    }
}

// Whether a message names the file it was given ("f.x").
inline bool NamesFile(const std::string& message) { return message.rfind("f.x", 0) == 0; }

template <typename Entries>
void CheckConfig(const Entries& parsed) {
    for (const auto& d : parsed.errors) {
        FuzzCheck(d.file == "f.x" && !d.message.empty(), "config error without its file");
    }
}

// Runs one input; true when the parser accepted it (for the test's statistics).
inline bool FuzzParsersOnce(const uint8_t* data, size_t size) {
    if (size == 0) return false;
    const Parser parser = static_cast<Parser>(data[0] % static_cast<int>(Parser::COUNT));
    const std::string text(reinterpret_cast<const char*>(data + 1), size - 1);
    const std::string file = "f.x";
    switch (parser) {
        case Parser::FIELD: {
            const world::FieldLoad load = world::ParseFieldSpec(text, file);
            for (const world::Diagnostic& d : load.errors) {
                FuzzCheck(NamesFile(d.ToString()) && !d.message.empty(), "field error");
            }
            if (!load.ok()) return false;
            const world::FieldLoad again = world::ParseFieldSpec(world::DumpFieldSpec(load.spec), file);
            FuzzCheck(again.ok(), "a field that loads does not load from its dump");
            for (const world::FieldParameter& p : world::FieldParameters()) {
                FuzzCheck(again.spec.*(p.member) == load.spec.*(p.member), "dump changed a value");
                FuzzCheck(load.spec.*(p.member) >= p.min && load.spec.*(p.member) <= p.max,
                          "a value outside its range loaded");
            }
            return true;
        }
        case Parser::MATCH: {
            const world::MatchParse parsed = world::ParseMatch(text, file);
            if (!parsed.spec) {
                FuzzCheck(NamesFile(parsed.error), "match error without its file");
                return false;
            }
            const world::FieldSpec field = world::DefaultField2004();
            const world::FieldGeometry geometry = world::BuildGeometry(field);
            for (const world::MatchRobot& r : parsed.spec->robots) {
                FuzzCheck(!world::CheckRobotName(r.name), "a match robot name the world refuses");
                FuzzCheck(!world::RobotPlacementError(field, geometry, r.x_mm, r.y_mm,
                                                      r.heading_deg * 3.14159265358979323846 / 180.0),
                          "a match start the world refuses");
            }
            return true;
        }
        case Parser::SUMMARY: {
            const world::SummaryParse parsed = world::ParseSummary(text, file);
            if (!parsed.summary) FuzzCheck(NamesFile(parsed.error), "summary error without its file");
            return parsed.summary.has_value();
        }
        case Parser::JSON: {
            std::string error;
            const std::optional<nlohmann::json> value = world::ParseJson(text, &error);
            if (!value) FuzzCheck(!error.empty(), "JSON error without a reason");
            return value.has_value();
        }
        case Parser::OBJECT_CFG: {
            const auto parsed = aperios::ParseObjectCfg(text, file);
            CheckConfig(parsed);
            return parsed.errors.empty();
        }
        case Parser::CONNECT_CFG: {
            const auto parsed = aperios::ParseConnectCfg(text, file);
            CheckConfig(parsed);
            return parsed.errors.empty();
        }
        case Parser::DESIGN_DB: {
            const auto parsed = aperios::ParseDesignDb(text, file);
            CheckConfig(parsed);
            return parsed.errors.empty();
        }
        case Parser::STUB_CFG: {
            const aperios::stubgen::ParseResult parsed = aperios::stubgen::Parse(text, file);
            if (parsed.Ok()) {
                aperios::stubgen::Generate(*parsed.config);
            } else {
                FuzzCheck(!parsed.diagnostics.empty(), "stub.cfg refused without a diagnostic");
            }
            return parsed.Ok();
        }
        case Parser::SCENE:
        case Parser::SCENARIO:
        case Parser::CDT:
            try {
                if (parser == Parser::SCENE) camera::ParseScene(text, file);
                if (parser == Parser::SCENARIO) camera::ParseScenario(text, file);
                if (parser == Parser::CDT) camera::ParseCdtTable(text, file);
                return true;
            } catch (const camera::ParseError& e) {
                FuzzCheck(NamesFile(e.what()), "camera file error without its file");
                return false;
            }
        case Parser::CMOS_PROFILE:
            try {
                camera::ParseProfile(text, file);
                return true;
            } catch (const camera::ProfileError& e) {
                FuzzCheck(NamesFile(e.what()), "profile error without its file");
                return false;
            }
        case Parser::COUNT:
            break;
    }
    return false;
}

}  // namespace fuzz_test
