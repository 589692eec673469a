// Tests the whole camera frame where methods fail (camera issue, part 11):
// the real renderer drawing the shipped field band by band, the full CMOS
// model, the multiresolution filter and the colour detection engine with the
// field's colour table. A ball filling the view or covering the lens is ball
// colour in every pixel of layer C; straight down sees carpet, straight up
// the background and no colour class; a head turning at 5 deg/ms caps the
// bands and still gives a defined image; the robot's own leg shows in its
// colour. Also that the renderer's reuse of an identical band gives the
// pixels a fresh draw gives, and the colour table file's errors.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "camera/cdt.h"
#include "camera/cdt_file.h"
#include "camera/cmos.h"
#include "camera/multires.h"
#include "camera/pose.h"
#include "camera/renderer.h"
#include "camera/robot.h"
#include "camera/scene.h"

namespace {

constexpr double DEG = 3.14159265358979323846 / 180.0;
const std::string DATA = std::string(AIBO_SOURCE_DIR) + "/data/";
constexpr int LAYER_C_PIXELS = camera::LAYER_M_WIDTH * camera::LAYER_M_HEIGHT;

// One frame through everything a captured frame goes through.
struct Result {
    camera::YCrCbImage sensor;
    std::vector<std::uint8_t> layer_c;
    std::uint32_t counts[camera::CDT_CHANNELS] = {};
    camera::BandPlan plan;
};

class FramePipeline : public ::testing::Test {
protected:
    static void SetUpTestSuite() {
        s_scene = new camera::FieldScene(camera::LoadScene(DATA + "scenes/field_2004.scene"));
        s_renderer = new camera::Renderer(*s_scene);
        s_colours = new camera::CdtColours(camera::LoadCdtTable(DATA + "camera/field_colours.cdt"));
        s_model = new camera::CmosModel(camera::Preset("full"));
    }
    static void TearDownTestSuite() {
        delete s_model;
        delete s_colours;
        delete s_renderer;
        delete s_scene;
    }

    // `pose_at(t_ms)` gives the camera at a band's time; the motion says how
    // fast it turns, for the band plan and the motion blur.
    template <typename PoseAt>
    static Result Run(PoseAt pose_at, const camera::WorldState& state,
                      const camera::FrameMotion& motion, int own_robot = -1) {
        Result r;
        camera::RowRenderer render = [&](double t_ms, int r0, int r1, camera::RgbImage& out) {
            s_renderer->RenderRows(pose_at(t_ms), state, r0, r1, out, own_robot);
        };
        camera::CmosBuffers buffers;
        r.plan = s_model->PlanBands(motion);
        s_model->Frame(render, camera::CameraSettings{}, motion, r.sensor, buffers);
        std::vector<std::uint8_t> h(
            camera::MultiresLayerBytes(camera::LAYER_H_WIDTH, camera::LAYER_H_HEIGHT));
        std::vector<std::uint8_t> m(
            camera::MultiresLayerBytes(camera::LAYER_M_WIDTH, camera::LAYER_M_HEIGHT));
        std::vector<std::uint8_t> l(
            camera::MultiresLayerBytes(camera::LAYER_L_WIDTH, camera::LAYER_L_HEIGHT));
        r.layer_c.resize(LAYER_C_PIXELS);
        camera::MultiresFilter(r.sensor, h.data(), m.data(), l.data());
        camera::CdtEngine(s_colours->table)
            .Detect(m.data(), camera::LAYER_M_WIDTH, camera::LAYER_M_HEIGHT, camera::MULTIRES_BANDS,
                    r.layer_c.data(), r.counts);
        return r;
    }
    static Result Still(const camera::CameraPose& pose, const camera::WorldState& state,
                        int own_robot = -1) {
        return Run([&](double) { return pose; }, state, camera::FrameMotion{}, own_robot);
    }
    static int Channel(const char* name) { return s_colours->Find(name); }

    static camera::FieldScene* s_scene;
    static camera::Renderer* s_renderer;
    static camera::CdtColours* s_colours;
    static camera::CmosModel* s_model;
};
camera::FieldScene* FramePipeline::s_scene = nullptr;
camera::Renderer* FramePipeline::s_renderer = nullptr;
camera::CdtColours* FramePipeline::s_colours = nullptr;
camera::CmosModel* FramePipeline::s_model = nullptr;

camera::WorldState PinkBallAt(double x, double y, double z) {
    camera::WorldState state;
    state.has_ball = true;
    state.ball.colour = camera::BallColour::PINK;
    state.ball.position[0] = x;
    state.ball.position[1] = y;
    state.ball.position[2] = z;
    return state;
}

TEST_F(FramePipeline, BallFillingTheViewIsBallColourEverywhere) {
    // 60 mm from the ball's centre (18 mm from its surface) the ball spans
    // 88 deg, more than the view's diagonal; vignetting darkens the corners
    // and the noise moves Y, and every pixel stays in the pink class.
    const int pink = Channel("pink");
    ASSERT_GE(pink, 0);
    const Result r = Still(camera::MakeCameraPose(0, 0, 100, 0, 0, 0), PinkBallAt(60, 0, 100));
    EXPECT_EQ(r.counts[pink], static_cast<std::uint32_t>(LAYER_C_PIXELS));
    for (std::uint8_t bits : r.layer_c) ASSERT_TRUE(bits & (1u << pink));
}

TEST_F(FramePipeline, BallOnTheLensIsBallColourEverywhere) {
    // Closer than the ball's radius plus the near plane the renderer fills
    // the view with the ball's colour at ambient light.
    const int pink = Channel("pink");
    const Result r = Still(camera::MakeCameraPose(0, 0, 100, 0, 0, 0), PinkBallAt(30, 0, 100));
    EXPECT_EQ(r.counts[pink], static_cast<std::uint32_t>(LAYER_C_PIXELS));
}

TEST_F(FramePipeline, StraightDownSeesCarpet) {
    // 300 mm over a spot of plain carpet between the centre circle and the
    // penalty area, looking straight down: the view is green.
    const Result r =
        Still(camera::MakeCameraPose(700, 600, 300, 0, -90 * DEG, 0), camera::WorldState{});
    EXPECT_GT(r.counts[Channel("green")], 0.95 * LAYER_C_PIXELS);
}

TEST_F(FramePipeline, StraightUpSeesOnlyTheBackground) {
    // Above the walls there is nothing: the background's grey is no colour
    // class, and its Y is the background's (60) darkened by the vignetting
    // within a few levels of noise.
    const Result r = Still(camera::MakeCameraPose(0, 0, 300, 0, 90 * DEG, 0), camera::WorldState{});
    for (int k = 0; k < camera::CDT_CHANNELS; ++k) EXPECT_EQ(r.counts[k], 0u) << "channel " << k;
    for (std::uint8_t y : r.sensor.y.data) {
        ASSERT_LE(y, 66);
        ASSERT_GE(y, 35);
    }
}

TEST_F(FramePipeline, VeryFastHeadCapsTheBandsAndGivesAnImage) {
    // 5 deg/ms turns the head 200 deg in a frame: the plan would want more
    // bands than rows and is capped at one band per row (the full preset's
    // max_bands is the height), each row rendered at its own time; the frame
    // is still a whole, defined image (the carpet seen from a panning robot)
    // and the motion blur stays within the image.
    camera::FrameMotion motion;
    motion.pan_deg_per_ms = 5.0;
    camera::RobotState robot;
    robot.joints.tilt = -30 * DEG;
    camera::WorldState state;
    state.robots.push_back(robot);
    const double period = s_model->Profile().frame_period_ms;
    const Result r = Run(
        [&](double t_ms) {
            camera::RobotState turned = robot;
            turned.joints.pan += 5.0 * (t_ms - period / 2) * DEG;
            return camera::RobotCameraPose(turned);
        },
        state, motion, 0);
    ASSERT_EQ(s_model->Profile().max_bands, camera::SENSOR_HEIGHT);
    EXPECT_EQ(static_cast<int>(r.plan.bands.size()), camera::SENSOR_HEIGHT);
    for (const auto& band : r.plan.bands) ASSERT_EQ(band.row_end - band.row_begin, 1);
    EXPECT_EQ(r.sensor.Width(), camera::SENSOR_WIDTH);
    EXPECT_EQ(r.sensor.Height(), camera::SENSOR_HEIGHT);
    EXPECT_GT(r.counts[Channel("green")], 0.3 * LAYER_C_PIXELS);
    double length_x = 0, length_y = 0;
    s_model->MotionBlurLength(motion, camera::CameraSettings{}, length_x, length_y);
    EXPECT_LE(length_x, camera::SENSOR_WIDTH);
}

TEST(FramePlan, CappedBandsReportTheErrorLeft) {
    // With fewer bands allowed than the motion needs, the plan keeps to the
    // cap and says how far off in time (pixels) its worst row is.
    camera::CmosProfile profile = camera::Preset("full");
    profile.max_bands = 16;
    const camera::CmosModel model(profile);
    camera::FrameMotion motion;
    motion.pan_deg_per_ms = 5.0;
    const camera::BandPlan plan = model.PlanBands(motion);
    EXPECT_EQ(plan.bands.size(), 16u);
    EXPECT_GT(plan.max_error_px, 10 * profile.band_error_px);
}

TEST_F(FramePipeline, OwnLegInViewShowsInItsColour) {
    // The head turned 30 deg left and tilted fully down sees the left fore
    // leg reaching forward (render_test's view), here through the CMOS model:
    // the uniform's blue (Cb well above Cr) fills part of the image; the
    // same pose with no robot drawn has none of it.
    camera::RobotState robot;
    robot.team = camera::Team::BLUE;
    robot.joints.tilt = -80 * DEG;
    robot.joints.pan = 30 * DEG;
    robot.joints.legs[0] = {30 * DEG, 10 * DEG, 30 * DEG};
    camera::WorldState state;
    state.robots.push_back(robot);
    const camera::CameraPose pose = camera::RobotCameraPose(robot);
    auto blue = [](const Result& r) {
        int n = 0;
        for (std::size_t i = 0; i < r.sensor.y.data.size(); ++i) {
            if (r.sensor.cb.data[i] > 150 && r.sensor.cr.data[i] < 125) ++n;
        }
        return n;
    };
    const int with_body = blue(Still(pose, state, 0));
    EXPECT_GT(with_body, 1000);
    EXPECT_LT(blue(Still(pose, camera::WorldState{})), with_body / 20);
}

TEST_F(FramePipeline, ReusedBandIsTheSameAsADrawnOne) {
    // The renderer skips the draw of a band asked for twice with equal
    // inputs; the pixels must be those a fresh renderer draws, and a changed
    // input draws again.
    const camera::WorldState state = camera::LoadScenario(DATA + "scenarios/pink_ball.scenario");
    const camera::CameraPose pose = camera::RobotCameraPose(state.robots[0]);
    camera::RgbImage first, second, fresh;
    s_renderer->Render(pose, state, first, 0);
    EXPECT_FALSE(s_renderer->LastStats().reused);
    const int drawn = s_renderer->LastStats().objects_drawn;
    s_renderer->Render(pose, state, second, 0);
    EXPECT_TRUE(s_renderer->LastStats().reused);
    EXPECT_EQ(s_renderer->LastStats().objects_drawn, drawn);
    camera::Renderer other(*s_scene);
    other.Render(pose, state, fresh, 0);
    EXPECT_EQ(second.rgb, first.rgb);
    EXPECT_EQ(second.rgb, fresh.rgb);
    // Another renderer drew something else in between (OSMesa may share one
    // framebuffer among contexts of one size): the band is drawn again.
    camera::RgbImage elsewhere;
    other.Render(camera::MakeCameraPose(0, 0, 300, 0, -90 * DEG, 0), state, elsewhere);
    s_renderer->Render(pose, state, second, 0);
    EXPECT_FALSE(s_renderer->LastStats().reused);
    EXPECT_EQ(second.rgb, fresh.rgb);
    s_renderer->Render(pose, state, second, 0);
    EXPECT_TRUE(s_renderer->LastStats().reused);
    EXPECT_EQ(second.rgb, fresh.rgb);
    camera::WorldState moved = state;
    moved.ball.position[0] += 1.0;
    s_renderer->Render(pose, moved, second, 0);
    EXPECT_FALSE(s_renderer->LastStats().reused);
    s_renderer->RenderRows(pose, moved, 0, 100, second, 0);
    EXPECT_FALSE(s_renderer->LastStats().reused);  // another band
}

TEST_F(FramePipeline, BandReusedWhileOnlyWhatIsOutOfItMoves) {
    // A robot or ball outside the band adds no pixel: one that moves there
    // (or leaves the view) keeps the band's draw; one that moves in view, or
    // comes into it, draws it again. Each reused band is what a fresh
    // renderer draws from the same inputs.
    camera::WorldState state = camera::LoadScenario(DATA + "scenarios/pink_ball.scenario");
    camera::RobotState behind;  // 1 m behind the camera, facing it
    behind.team = camera::Team::BLUE;
    behind.x = state.robots[0].x + 1000;
    behind.y = state.robots[0].y;
    behind.heading = 180 * DEG;
    state.robots.push_back(behind);
    camera::RobotState ahead = behind;  // 1 m ahead, in view
    ahead.x = state.robots[0].x - 1000;
    state.robots.push_back(ahead);
    const camera::CameraPose pose = camera::RobotCameraPose(state.robots[0]);
    camera::RgbImage image, fresh;
    s_renderer->Render(pose, state, image, 0);
    ASSERT_FALSE(s_renderer->LastStats().reused);
    ASSERT_EQ(s_renderer->LastStats().robots_drawn, 1);  // the one ahead; its own body is not in view
    auto same_as_fresh = [&](const camera::WorldState& w) {
        camera::Renderer other(*s_scene);
        other.Render(pose, w, fresh, 0);
        return image.rgb == fresh.rgb;
    };
    camera::WorldState moved = state;
    moved.robots[1].y += 300;  // still behind
    moved.robots[1].joints.pan = 0.5;
    s_renderer->Render(pose, moved, image, 0);
    EXPECT_TRUE(s_renderer->LastStats().reused);
    EXPECT_TRUE(same_as_fresh(moved));
    moved.ball.position[0] += 3000;  // the ball rolls behind the camera
    s_renderer->Render(pose, moved, image, 0);
    EXPECT_FALSE(s_renderer->LastStats().reused);  // it was in view: it leaves a hole
    moved.ball.position[1] += 100;                 // and rolls on, out of view
    s_renderer->Render(pose, moved, image, 0);
    EXPECT_TRUE(s_renderer->LastStats().reused);
    EXPECT_TRUE(same_as_fresh(moved));
    moved.robots[2].joints.tilt = -0.3;  // the robot in view nods
    s_renderer->Render(pose, moved, image, 0);
    EXPECT_FALSE(s_renderer->LastStats().reused);
    moved.robots[1].x = ahead.x + 200;  // the one behind comes into view
    moved.robots[1].y = ahead.y + 400;
    s_renderer->Render(pose, moved, image, 0);
    EXPECT_FALSE(s_renderer->LastStats().reused);
    EXPECT_EQ(s_renderer->LastStats().robots_drawn, 2);
    EXPECT_TRUE(same_as_fresh(moved));
    s_renderer->Render(pose, moved, image, 0);  // drawn again: another renderer drew since
    EXPECT_FALSE(s_renderer->LastStats().reused);
    moved.robots[0].joints.legs[1][0] += 0.05;  // its own hind leg, out of view, moves
    s_renderer->Render(pose, moved, image, 0);
    EXPECT_TRUE(s_renderer->LastStats().reused);
}

TEST(CdtTableFile, FieldTableNamesItsChannels) {
    const camera::CdtColours c = camera::LoadCdtTable(DATA + "camera/field_colours.cdt");
    EXPECT_EQ(c.Find("pink"), 0);
    EXPECT_EQ(c.Find("white"), 5);
    EXPECT_EQ(c.Find("purple"), -1);
    // Box 0 covers Y 50..210: segments 6..26, Cr 155..215, Cb 127..146.
    EXPECT_EQ(c.table.entry[0][5], camera::CDT_EMPTY);
    EXPECT_EQ(c.table.entry[0][6], camera::CdtEntry(215, 155, 146, 127));
    EXPECT_EQ(c.table.entry[0][26], camera::CdtEntry(215, 155, 146, 127));
    EXPECT_EQ(c.table.entry[0][27], camera::CDT_EMPTY);
    EXPECT_EQ(c.table.entry[7][10], camera::CDT_EMPTY);
}

TEST(CdtTableFile, BadLinesNameFileAndLine) {
    auto error = [](const std::string& text) {
        try {
            camera::ParseCdtTable(text, "t.cdt");
        } catch (const camera::ParseError& e) {
            return std::string(e.what());
        }
        return std::string("no error");
    };
    EXPECT_EQ(error("# ok\nbox 9 0 10 0 1 0 1\n").rfind("t.cdt:2: ", 0), 0u);
    EXPECT_EQ(error("channel 0 pink 1 2\n").rfind("t.cdt:1: ", 0), 0u);
    EXPECT_EQ(error("box 0 20 10 0 1 0 1\n").rfind("t.cdt:1: ", 0), 0u);
    EXPECT_EQ(error("box 0 0 300 0 1 0 1\n").rfind("t.cdt:1: ", 0), 0u);
    EXPECT_EQ(error("\nlamp 0\n").rfind("t.cdt:2: unknown record", 0), 0u);
    EXPECT_EQ(error("box 0 0 10 0 1 0 1 7\n").rfind("t.cdt:1: ", 0), 0u);
    EXPECT_EQ(error("channel 1 x 1 2 3\nbox 1 0 255 0 255 0 255\n"), "no error");
    // Two names for one channel: the second would silently win.
    EXPECT_EQ(error("channel 1 x 1 2 3\n\nchannel 1 y 4 5 6\n"),
              "t.cdt:3: channel 1 is already named on line 1");
}

}  // namespace
