// Tests MsPath (aperios/ms_path.h): robot paths under /MS matched against a
// host folder ignoring case, as on the AIBO's FAT memory stick; creation
// paths; refusal of ".." escapes and of paths outside /MS; and the
// process-wide stick setting.
#include "aperios/ms_path.h"

#include <gtest/gtest.h>
#include <stdlib.h>

#include <filesystem>
#include <fstream>
#include <string>

namespace aperios {
namespace {

namespace fs = std::filesystem;

// A scratch folder holding a stick tree MS/ with mixed-case names, and a file
// beside MS/ that no robot path may reach.
class MsPathTest : public ::testing::Test {
protected:
    void SetUp() override {
        std::string pattern = (fs::path(::testing::TempDir()) / "ms_path_test.XXXXXX").string();
        ASSERT_NE(::mkdtemp(pattern.data()), nullptr);
        m_scratch = pattern;
        m_root = m_scratch / "MS";
        fs::create_directories(m_root / "OPEN-R/MW/CONF");
        fs::create_directories(m_root / "OPEN-R/MW/DATA/P");
        fs::create_directories(m_root / "OPEN-R/MW/OBJS");
        fs::create_directories(m_root / "OPEN-R/SYSTEM");
        Touch(m_root / "OPEN-R/MW/CONF/OBJECT.CFG");
        Touch(m_root / "OPEN-R/MW/DATA/P/found.wav");
        Touch(m_root / "OPEN-R/MW/OBJS/BlinkLed.bin");
        Touch(m_scratch / "outside.txt");
    }

    void TearDown() override {
        std::error_code ec;
        fs::remove_all(m_scratch, ec);
    }

    static void Touch(const fs::path& file) { std::ofstream(file) << "x"; }

    fs::path m_scratch;
    fs::path m_root;
};

TEST(MsPathStaticTest, RecognisesRobotPaths) {
    EXPECT_TRUE(MsPath::IsRobotPath("/MS"));
    EXPECT_TRUE(MsPath::IsRobotPath("/MS/"));
    EXPECT_TRUE(MsPath::IsRobotPath("/MS/OPEN-R/MW/OBJS/X.BIN"));
    EXPECT_TRUE(MsPath::IsRobotPath("/ms/open-r"));
    EXPECT_TRUE(MsPath::IsRobotPath("/mS"));
    EXPECT_FALSE(MsPath::IsRobotPath(""));
    EXPECT_FALSE(MsPath::IsRobotPath("/"));
    EXPECT_FALSE(MsPath::IsRobotPath("/M"));
    EXPECT_FALSE(MsPath::IsRobotPath("/MSX"));
    EXPECT_FALSE(MsPath::IsRobotPath("/MSX/OPEN-R"));
    EXPECT_FALSE(MsPath::IsRobotPath("MS/OPEN-R"));
    EXPECT_FALSE(MsPath::IsRobotPath("/tmp/MS/OPEN-R"));
    EXPECT_FALSE(MsPath::IsRobotPath("OPEN-R/MW"));
}

TEST_F(MsPathTest, ResolvesExactNames) {
    MsPath ms(m_root);
    EXPECT_EQ(ms.Resolve("/MS/OPEN-R/MW/CONF/OBJECT.CFG"), m_root / "OPEN-R/MW/CONF/OBJECT.CFG");
    EXPECT_EQ(ms.Resolve("/MS/OPEN-R/MW/OBJS/BlinkLed.bin"),
              m_root / "OPEN-R/MW/OBJS/BlinkLed.bin");
}

TEST_F(MsPathTest, MatchesEachComponentIgnoringCase) {
    MsPath ms(m_root);
    EXPECT_EQ(ms.Resolve("/MS/OPEN-R/MW/DATA/P/FOUND.WAV"), m_root / "OPEN-R/MW/DATA/P/found.wav");
    EXPECT_EQ(ms.Resolve("/ms/open-r/mw/objs/BLINKLED.BIN"),
              m_root / "OPEN-R/MW/OBJS/BlinkLed.bin");
    EXPECT_EQ(ms.Resolve("/Ms/Open-R/Mw/Conf/object.cfg"), m_root / "OPEN-R/MW/CONF/OBJECT.CFG");
}

TEST_F(MsPathTest, ResolvesDirectoriesAndTheRoot) {
    MsPath ms(m_root);
    EXPECT_EQ(ms.Resolve("/MS/open-r/mw/data"), m_root / "OPEN-R/MW/DATA");
    EXPECT_EQ(ms.Resolve("/MS/OPEN-R/MW/DATA/"), m_root / "OPEN-R/MW/DATA");
    EXPECT_EQ(ms.Resolve("/MS"), m_root);
    EXPECT_EQ(ms.Resolve("/MS/"), m_root);
}

TEST_F(MsPathTest, IgnoresRepeatedSlashesAndDots) {
    MsPath ms(m_root);
    EXPECT_EQ(ms.Resolve("/MS//OPEN-R///MW/./CONF/OBJECT.CFG"),
              m_root / "OPEN-R/MW/CONF/OBJECT.CFG");
    EXPECT_EQ(ms.Resolve("/MS/OPEN-R/SYSTEM/../MW/CONF/OBJECT.CFG"),
              m_root / "OPEN-R/MW/CONF/OBJECT.CFG");
    // ".." back up to /MS itself is still inside the stick.
    EXPECT_EQ(ms.Resolve("/MS/OPEN-R/.."), m_root);
}

TEST_F(MsPathTest, AbsentPathsDoNotResolve) {
    MsPath ms(m_root);
    EXPECT_FALSE(ms.Resolve("/MS/OPEN-R/MW/DATA/P/LOST.WAV"));
    EXPECT_FALSE(ms.Resolve("/MS/OPEN-R/MW/NOPE/FOUND.WAV"));
    // A file is not a directory to descend into.
    EXPECT_FALSE(ms.Resolve("/MS/OPEN-R/MW/CONF/OBJECT.CFG/X"));
}

TEST_F(MsPathTest, PathsOutsideMsDoNotResolve) {
    MsPath ms(m_root);
    EXPECT_FALSE(ms.Resolve(""));
    EXPECT_FALSE(ms.Resolve("OPEN-R/MW/CONF/OBJECT.CFG"));
    EXPECT_FALSE(ms.Resolve((m_root / "OPEN-R/MW/CONF/OBJECT.CFG").string()));
    EXPECT_FALSE(ms.Resolve("/MSX/OPEN-R/MW/CONF/OBJECT.CFG"));
    EXPECT_FALSE(ms.ResolveForCreate("/tmp/NEW.TXT"));
    EXPECT_FALSE(ms.ResolveForCreate("NEW.TXT"));
}

TEST_F(MsPathTest, RefusesToEscapeTheRoot) {
    MsPath ms(m_root);
    ASSERT_TRUE(fs::exists(m_root / ".." / "outside.txt"));
    EXPECT_FALSE(ms.Resolve("/MS/.."));
    EXPECT_FALSE(ms.Resolve("/MS/../outside.txt"));
    EXPECT_FALSE(ms.Resolve("/MS/OPEN-R/../../outside.txt"));
    EXPECT_FALSE(ms.Resolve("/MS/OPEN-R/MW/../../../outside.txt"));
    EXPECT_FALSE(ms.Resolve("/MS/./../MS/OPEN-R"));
    EXPECT_FALSE(ms.ResolveForCreate("/MS/../created.txt"));
    EXPECT_FALSE(ms.ResolveForCreate("/MS/OPEN-R/../../created.txt"));
    EXPECT_FALSE(fs::exists(m_scratch / "created.txt"));
}

TEST_F(MsPathTest, CreateKeepsTheNewNamesSpelling) {
    MsPath ms(m_root);
    EXPECT_EQ(ms.ResolveForCreate("/MS/OPEN-R/MW/DATA/P/NEW.TXT"),
              m_root / "OPEN-R/MW/DATA/P/NEW.TXT");
    // The parent is matched ignoring case; the new name stays as given.
    EXPECT_EQ(ms.ResolveForCreate("/ms/open-r/mw/data/p/New.txt"),
              m_root / "OPEN-R/MW/DATA/P/New.txt");
    EXPECT_EQ(ms.ResolveForCreate("/MS/OPEN-R/MW/NEWDIR/"), m_root / "OPEN-R/MW/NEWDIR");
}

TEST_F(MsPathTest, CreateReusesAnExistingEntryIgnoringCase) {
    MsPath ms(m_root);
    // As on FAT, writing FOUND.WAV overwrites found.wav rather than adding a twin.
    EXPECT_EQ(ms.ResolveForCreate("/MS/OPEN-R/MW/DATA/P/FOUND.WAV"),
              m_root / "OPEN-R/MW/DATA/P/found.wav");
    EXPECT_EQ(ms.ResolveForCreate("/MS/open-r/mw/objs"), m_root / "OPEN-R/MW/OBJS");
    EXPECT_EQ(ms.ResolveForCreate("/MS"), m_root);
}

TEST_F(MsPathTest, CreateNeedsAnExistingParentDirectory) {
    MsPath ms(m_root);
    EXPECT_FALSE(ms.ResolveForCreate("/MS/OPEN-R/MW/NOPE/NEW.TXT"));
    EXPECT_FALSE(ms.ResolveForCreate("/MS/OPEN-R/MW/CONF/OBJECT.CFG/NEW.TXT"));
}

TEST_F(MsPathTest, AMissingRootResolvesNothing) {
    MsPath ms(m_scratch / "NO_STICK");
    EXPECT_FALSE(ms.Resolve("/MS"));
    EXPECT_FALSE(ms.Resolve("/MS/OPEN-R"));
    EXPECT_FALSE(ms.ResolveForCreate("/MS"));
    EXPECT_FALSE(ms.ResolveForCreate("/MS/NEW.TXT"));
}

TEST_F(MsPathTest, PrefersTheExactSpellingAmongCaseTwins) {
    // Only a case-sensitive host can hold two names FAT would see as one.
    fs::path p = m_root / "OPEN-R/MW/DATA/P";
    Touch(p / "Twin.txt");
    Touch(p / "TWIN.TXT");
    MsPath ms(m_root);
    EXPECT_EQ(ms.Resolve("/MS/OPEN-R/MW/DATA/P/Twin.txt"), p / "Twin.txt");
    EXPECT_EQ(ms.Resolve("/MS/OPEN-R/MW/DATA/P/TWIN.TXT"), p / "TWIN.TXT");
    // Neither exact: the smallest name, whatever the directory order.
    EXPECT_EQ(ms.Resolve("/MS/OPEN-R/MW/DATA/P/twin.txt"), p / "TWIN.TXT");
}

TEST_F(MsPathTest, FollowsLinksInsideTheTree) {
    // A runner may link built objects into a stick tree.
    fs::create_symlink(m_scratch / "outside.txt", m_root / "OPEN-R/MW/OBJS/LINKED.BIN");
    fs::create_symlink(m_root / "OPEN-R/MW/DATA", m_root / "OPEN-R/MW/DataLink");
    fs::create_symlink(m_scratch / "gone.txt", m_root / "OPEN-R/MW/OBJS/Dangling.bin");
    MsPath ms(m_root);
    EXPECT_EQ(ms.Resolve("/MS/OPEN-R/MW/OBJS/linked.bin"), m_root / "OPEN-R/MW/OBJS/LINKED.BIN");
    EXPECT_EQ(ms.Resolve("/MS/OPEN-R/MW/DATALINK/P/FOUND.WAV"),
              m_root / "OPEN-R/MW/DataLink/P/found.wav");
    // A dangling link is still an entry (lstat and unlink act on it).
    EXPECT_EQ(ms.Resolve("/MS/OPEN-R/MW/OBJS/DANGLING.BIN"),
              m_root / "OPEN-R/MW/OBJS/Dangling.bin");
}

TEST_F(MsPathTest, NormalisesTheRootItself) {
    MsPath with_slash(m_root.string() + "/");
    EXPECT_EQ(with_slash.Root(), m_root);
    EXPECT_EQ(with_slash.Resolve("/MS/OPEN-R/MW/DATA/P/FOUND.WAV"),
              m_root / "OPEN-R/MW/DATA/P/found.wav");
    MsPath dotted(m_root / "OPEN-R" / "..");
    EXPECT_EQ(dotted.Root(), m_root);
    EXPECT_TRUE(MsPath("relative/MS").Root().is_absolute());
}

TEST_F(MsPathTest, ProcessRootIsSetAndCleared) {
    SetProcessMsRoot(m_root);
    ASSERT_NE(ProcessMsRoot(), nullptr);
    EXPECT_EQ(ProcessMsRoot()->Root(), m_root);
    EXPECT_EQ(ProcessMsRoot()->Resolve("/MS/OPEN-R/MW/DATA/P/FOUND.WAV"),
              m_root / "OPEN-R/MW/DATA/P/found.wav");
    SetProcessMsRoot(m_scratch);
    EXPECT_EQ(ProcessMsRoot()->Root(), m_scratch);
    SetProcessMsRoot(std::nullopt);
    EXPECT_EQ(ProcessMsRoot(), nullptr);
}

}  // namespace
}  // namespace aperios
