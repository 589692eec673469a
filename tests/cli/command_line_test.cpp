// Tests the command-line registry (cli/command_line.h): the handlers run in the order of the
// arguments, once per occurrence; values in every form Boost accepts; an unknown option is
// named with the nearest known one; a missing value and a refused one are usage errors; and
// --help lists every option the registry holds.
#include "cli/command_line.h"

#include <gtest/gtest.h>

#include <sstream>
#include <string>
#include <vector>

namespace {

constexpr int USAGE = 7;

// A registry of every kind of entry, recording what its handlers saw.
struct Fixture {
    std::vector<std::string> seen;
    cli::CommandLine command_line{"prog", "usage: prog [options] FILE\n", USAGE};
    std::string out, err;

    Fixture() {
        auto record = [this](const std::string& what) {
            return [this, what](const std::string& value) -> std::string {
                seen.push_back(what + "=" + value);
                return "";
            };
        };
        command_line.Value("--duration", "SECONDS", "how long", record("duration"));
        command_line.Value("--offset", "K", "may be negative", record("offset"));
        command_line.Value("-o", "DIR", "a short one", record("o"));
        command_line.Flag("--lifted", "a flag", [this] { seen.push_back("lifted"); });
        command_line.Section("tracing:");
        command_line.Kind("--trace", "", "FILE", "messages", record("trace"));
        command_line.Kind("--trace", "joints", "FILE", "joints", record("joints"));
        command_line.Value("--count", "N", "refuses what is not a digit",
                           [](const std::string& value) -> std::string {
                               if (value.find_first_not_of("0123456789") != std::string::npos) {
                                   return "--count: not a count: " + value;
                               }
                               return "";
                           });
        command_line.MissingValue("-o", "a directory");
        command_line.Positional(record("file"));
    }

    std::optional<int> Parse(std::vector<std::string> args) {
        args.insert(args.begin(), "prog");
        std::vector<const char*> argv;
        for (const std::string& arg : args) argv.push_back(arg.c_str());
        std::ostringstream o, e;
        std::optional<int> status =
            command_line.Parse(static_cast<int>(argv.size()), argv.data(), o, e);
        out = o.str();
        err = e.str();
        return status;
    }
};

TEST(CommandLine, HandlersRunInTheOrderGivenOncePerOccurrence) {
    Fixture f;
    EXPECT_EQ(f.Parse({"--duration", "5", "a.cfg", "--trace=t1", "--lifted", "--trace",
                       "joints=j.csv", "--duration=6", "-o", "out", "-oout2"}),
              std::nullopt)
        << f.err;
    EXPECT_EQ(f.seen, (std::vector<std::string>{"duration=5", "file=a.cfg", "trace=t1", "lifted",
                                                "joints=j.csv", "duration=6", "o=out",
                                                "o=out2"}));
    EXPECT_EQ(f.err, "");
}

TEST(CommandLine, AValueMayStartWithADash) {
    Fixture f;
    EXPECT_EQ(f.Parse({"--offset", "-5", "--duration", "-1"}), std::nullopt) << f.err;
    EXPECT_EQ(f.seen, (std::vector<std::string>{"offset=-5", "duration=-1"}));
}

TEST(CommandLine, AnUnknownOptionIsNamedWithTheNearestKnownOne) {
    Fixture f;
    EXPECT_EQ(f.Parse({"--durration", "5"}), USAGE);
    EXPECT_NE(f.err.find("prog: unknown option --durration (did you mean --duration?)"),
              std::string::npos)
        << f.err;
    EXPECT_TRUE(f.seen.empty());
    // Nothing near: no guess.
    EXPECT_EQ(f.Parse({"--xylophone"}), USAGE);
    EXPECT_NE(f.err.find("unknown option --xylophone"), std::string::npos) << f.err;
    EXPECT_EQ(f.err.find("did you mean"), std::string::npos) << f.err;
    // No prefix is taken for the whole name.
    EXPECT_EQ(f.Parse({"--dur", "5"}), USAGE);
    EXPECT_NE(f.err.find("unknown option --dur"), std::string::npos) << f.err;
}

TEST(CommandLine, AMissingOrRefusedValueIsAUsageError) {
    Fixture f;
    EXPECT_EQ(f.Parse({"--duration"}), USAGE);
    EXPECT_EQ(f.err, "prog: --duration needs a value\n");
    EXPECT_EQ(f.Parse({"-o"}), USAGE);
    EXPECT_EQ(f.err, "prog: -o needs a directory\n");
    EXPECT_EQ(f.Parse({"--lifted=yes"}), USAGE);
    EXPECT_EQ(f.err, "prog: --lifted takes no value\n");
    // The handler's own words, after the program's name.
    EXPECT_EQ(f.Parse({"--count", "1", "--count", "12x"}), USAGE);
    EXPECT_EQ(f.err, "prog: --count: not a count: 12x\n");
}

TEST(CommandLine, HelpListsEveryOptionAndEveryKind) {
    Fixture f;
    EXPECT_EQ(f.Parse({"--duration", "1", "--help"}), 0);
    EXPECT_EQ(f.out, f.command_line.Help());
    EXPECT_EQ(f.out.rfind("usage: prog [options] FILE\n", 0), 0u) << f.out;
    for (const std::string& name : f.command_line.Names()) {
        EXPECT_NE(f.out.find("  " + name), std::string::npos) << name << "\n" << f.out;
    }
    EXPECT_NE(f.out.find("--trace FILE"), std::string::npos) << f.out;
    EXPECT_NE(f.out.find("--trace joints=FILE"), std::string::npos) << f.out;
    EXPECT_NE(f.out.find("tracing:\n"), std::string::npos) << f.out;
    EXPECT_EQ(f.Parse({"-h"}), 0);
    EXPECT_EQ(f.out, f.command_line.Help());
}

TEST(CommandLine, AProgramWithoutPositionalArgumentsRefusesThem) {
    cli::CommandLine command_line("prog", "usage: prog\n", 2);
    const char* argv[] = {"prog", "stray"};
    std::ostringstream out, err;
    EXPECT_EQ(command_line.Parse(2, argv, out, err), 2);
    EXPECT_EQ(err.str(), "prog: unexpected argument stray\n");
}

// The arguments as written, less the options a predicate picks: what a program passes on to
// run itself again with some options changed (aibo-robot's --find-races children). Both forms
// of a value go whole; a flag goes alone; positional arguments stay.
TEST(CommandLine, ArgumentsLeaveOutWhatIsDroppedAsWritten) {
    Fixture f;
    const std::vector<std::string> args = {"prog",       "MS",        "--duration=3", "--trace",
                                           "t.txt",      "--lifted",  "--trace",      "joints=j.csv",
                                           "--offset",   "-5",        "-o",           "out"};
    std::vector<const char*> argv;
    for (const std::string& arg : args) argv.push_back(arg.c_str());
    const int argc = static_cast<int>(argv.size());
    auto drop = [](const std::string& name, const std::string& value) {
        return name == "--duration" || name == "--lifted" ||
               (name == "--trace" && value.find('=') == std::string::npos);
    };
    EXPECT_EQ(f.command_line.Arguments(argc, argv.data(), drop),
              (std::vector<std::string>{"MS", "--trace", "joints=j.csv", "--offset", "-5", "-o",
                                        "out"}));
    auto keep = [](const std::string&, const std::string&) { return false; };
    EXPECT_EQ(f.command_line.Arguments(argc, argv.data(), keep),
              std::vector<std::string>(args.begin() + 1, args.end()));
}

}  // namespace
