// Tests the OSMesa renderer and the robot's head camera: the projection meets
// the ERS-210's field of view to the pixel, the pink ball lands in Sony's
// BallTrackingHead colour table, culling, band rendering, and the views where
// methods fail (straight down, straight up, the ball filling or covering the
// lens, the robot's own body in view).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "camera/colour.h"
#include "camera/pose.h"
#include "camera/renderer.h"
#include "camera/robot.h"
#include "camera/scene.h"

namespace {

constexpr double PI = 3.14159265358979323846;
constexpr double DEG = PI / 180.0;
const std::string DATA = std::string(AIBO_SOURCE_DIR) + "/data/";

// A shared renderer of the shipped field: one OSMesa context for the suite.
class RenderTest : public ::testing::Test {
protected:
    static void SetUpTestSuite() {
        s_scene = new camera::FieldScene(camera::LoadScene(DATA + "scenes/field_2004.scene"));
        s_renderer = new camera::Renderer(*s_scene);
    }
    static void TearDownTestSuite() {
        delete s_renderer;
        delete s_scene;
    }
    static camera::FieldScene* s_scene;
    static camera::Renderer* s_renderer;
};
camera::FieldScene* RenderTest::s_scene = nullptr;
camera::Renderer* RenderTest::s_renderer = nullptr;

camera::Rgb Pixel(const camera::RgbImage& image, int x, int y) {
    const std::uint8_t* p = image.Row(y) + 3 * x;
    return {p[0], p[1], p[2]};
}
bool Same(const camera::Rgb& a, const camera::Rgb& b) {
    return a.r == b.r && a.g == b.g && a.b == b.b;
}

// The pink ball's class in BallTrackingHead's table (Cr 150..230, Cb 120..190).
bool InPinkTable(const camera::Rgb& c) {
    const camera::YCrCb v = camera::RgbToYCrCb(c.r, c.g, c.b);
    return v.cr >= 150 && v.cr <= 230 && v.cb >= 120 && v.cb <= 190;
}

// A material's colour lit on a surface facing up, as the renderer shades it.
camera::Rgb LitUp(const camera::FieldScene& scene, const char* material) {
    const camera::Rgb c = scene.materials[scene.FindMaterial(material)].colour;
    const double s = scene.ambient + (1 - scene.ambient) * std::max(0.0, scene.light[2]);
    auto ch = [s](std::uint8_t v) { return static_cast<std::uint8_t>(std::round(v * s)); };
    return {ch(c.r), ch(c.g), ch(c.b)};
}

camera::WorldState BallAt(double x, double y, double z, camera::BallColour colour) {
    camera::WorldState state;
    state.has_ball = true;
    state.ball.colour = colour;
    state.ball.position[0] = x;
    state.ball.position[1] = y;
    state.ball.position[2] = z;
    return state;
}

TEST(Intrinsics, MeetBothAnglesOfView) {
    const camera::Intrinsics k = camera::Ers210Intrinsics();
    EXPECT_NEAR(2 * std::atan(k.cx / k.fx) / DEG, 57.6, 1e-9);
    EXPECT_NEAR(2 * std::atan(k.cy / k.fy) / DEG, 47.8, 1e-9);
    EXPECT_GT(k.fy, k.fx);  // 352 / 288 is wider than the lens's angles
}

TEST(Colour, ConversionIsBt601FullRange) {
    const camera::YCrCb white = camera::RgbToYCrCb(255, 255, 255);
    EXPECT_EQ(white.y, 255);
    EXPECT_EQ(white.cr, 128);
    EXPECT_EQ(white.cb, 128);
    const camera::YCrCb red = camera::RgbToYCrCb(255, 0, 0);
    EXPECT_EQ(red.y, 76);    // 0.299 * 255
    EXPECT_EQ(red.cr, 255);  // 128 + 0.713 * 178.8, clamped
    EXPECT_EQ(red.cb, 85);   // 128 - 0.564 * 76.2
}

TEST_F(RenderTest, DriverIsMesa) {
    // Rendering tests run on the CPU: llvmpipe or softpipe.
    const std::string driver = s_renderer->DriverName();
    EXPECT_TRUE(driver.find("llvmpipe") != std::string::npos ||
                driver.find("softpipe") != std::string::npos)
        << driver;
}

TEST_F(RenderTest, PointAtKnownAngleLandsOnExpectedPixel) {
    // A small ball far away in an empty scene (only the materials), seen by a
    // level camera looking along +x: its centroid must fall where the
    // pinhole puts the direction, to within a pixel.
    camera::FieldScene empty;
    empty.materials = s_scene->materials;
    empty.ball_radius = 10.0;
    empty.background = {0, 0, 0};
    camera::Renderer renderer(empty);
    const camera::Intrinsics& k = renderer.GetIntrinsics();
    const camera::CameraPose pose = camera::MakeCameraPose(0, 0, 500, 0, 0, 0);
    const double cases[][2] = {{0, 0}, {10, 5}, {-20, 12}, {25, -18}, {-27, -22}};
    for (const auto& c : cases) {
        const double right = c[0] * DEG, down = c[1] * DEG;
        // Direction: tan(right) across, tan(down) down per unit forward.
        const double d = 3000.0;
        const camera::WorldState state =
            BallAt(d, -d * std::tan(right), 500 - d * std::tan(down), camera::BallColour::PINK);
        camera::RgbImage image;
        renderer.Render(pose, state, image);
        double sx = 0, sy = 0;
        int n = 0;
        for (int y = 0; y < image.height; ++y) {
            for (int x = 0; x < image.width; ++x) {
                const camera::Rgb p = Pixel(image, x, y);
                if (p.r + p.g + p.b > 0) {
                    sx += x;
                    sy += y;
                    ++n;
                }
            }
        }
        ASSERT_GT(n, 0) << c[0] << "," << c[1];
        // Pixel i covers [i, i + 1): the centroid of indices is u - 0.5.
        const double u = k.cx + k.fx * std::tan(right) - 0.5;
        const double v = k.cy + k.fy * std::tan(down) - 0.5;
        EXPECT_NEAR(sx / n, u, 1.0) << c[0] << "," << c[1];
        EXPECT_NEAR(sy / n, v, 1.0) << c[0] << "," << c[1];
    }
}

TEST_F(RenderTest, PinkBallLandsInBallTrackingHeadTable) {
    // The robot's view: camera at head height looking slightly down at the
    // ball 300 mm ahead.
    const camera::CameraPose pose = camera::MakeCameraPose(0, 0, 150, 0, -20 * DEG, 0);
    const camera::WorldState state = BallAt(300, 0, 42, camera::BallColour::PINK);
    camera::RgbImage image;
    s_renderer->Render(pose, state, image);
    ASSERT_TRUE(s_renderer->LastStats().ball_drawn);
    const camera::Intrinsics& k = s_renderer->GetIntrinsics();
    const camera::Vec3d c = camera::FieldPointToCamera(pose, {300, 0, 42});
    const int u = static_cast<int>(k.cx + k.fx * c.x / c.z);
    const int v = static_cast<int>(k.cy + k.fy * c.y / c.z);
    for (int dy = -5; dy <= 5; ++dy) {
        for (int dx = -5; dx <= 5; ++dx) {
            const camera::Rgb p = Pixel(image, u + dx, v + dy);
            EXPECT_TRUE(InPinkTable(p)) << int(p.r) << "," << int(p.g) << "," << int(p.b);
        }
    }
    // And the orange ball does not.
    s_renderer->Render(pose, BallAt(300, 0, 42, camera::BallColour::ORANGE), image);
    EXPECT_FALSE(InPinkTable(Pixel(image, u, v)));
}

TEST_F(RenderTest, StraightDownSeesOnlyCarpetAndLines) {
    // Over the centre spot: the halfway line and the centre circle in view.
    const camera::CameraPose pose = camera::MakeCameraPose(0, 0, 400, 0, -90 * DEG, 0);
    camera::RgbImage image;
    s_renderer->Render(pose, camera::WorldState(), image);
    const camera::Rgb carpet = LitUp(*s_scene, "carpet");
    const camera::Rgb white = LitUp(*s_scene, "white");
    int n_carpet = 0, n_white = 0, n_other = 0;
    for (int y = 0; y < image.height; ++y) {
        for (int x = 0; x < image.width; ++x) {
            const camera::Rgb p = Pixel(image, x, y);
            if (Same(p, carpet)) {
                ++n_carpet;
            } else if (Same(p, white)) {
                ++n_white;
            } else {
                ++n_other;
            }
        }
    }
    EXPECT_EQ(n_other, 0);
    EXPECT_GT(n_white, 1000);
    EXPECT_GT(n_carpet, n_white);
}

TEST_F(RenderTest, StraightUpSeesBackgroundOnly) {
    const camera::CameraPose pose = camera::MakeCameraPose(0, 0, 400, 0, 90 * DEG, 0);
    camera::RgbImage image;
    s_renderer->Render(pose, camera::WorldState(), image);
    for (int y = 0; y < image.height; ++y) {
        for (int x = 0; x < image.width; ++x) {
            ASSERT_TRUE(Same(Pixel(image, x, y), s_scene->background)) << x << "," << y;
        }
    }
}

TEST_F(RenderTest, BallFillingTheViewIsBallEverywhere) {
    // 60 mm ahead the ball spans 44 deg from its centre, more than the
    // image's corners (35 deg).
    const camera::CameraPose pose = camera::MakeCameraPose(0, 0, 42, 0, 0, 0);
    camera::RgbImage image;
    s_renderer->Render(pose, BallAt(60, 0, 42, camera::BallColour::PINK), image);
    for (int y = 0; y < image.height; ++y) {
        for (int x = 0; x < image.width; ++x) {
            ASSERT_TRUE(InPinkTable(Pixel(image, x, y))) << x << "," << y;
        }
    }
}

TEST_F(RenderTest, BallOnTheLensCoversIt) {
    // Closer than radius + near plane: every pixel the ball at ambient light.
    const camera::CameraPose pose = camera::MakeCameraPose(0, 0, 42, 0, 0, 0);
    const camera::Rgb pink = s_scene->materials[s_scene->FindMaterial("ball_pink")].colour;
    const camera::Rgb dim{static_cast<std::uint8_t>(std::round(pink.r * s_scene->ambient)),
                          static_cast<std::uint8_t>(std::round(pink.g * s_scene->ambient)),
                          static_cast<std::uint8_t>(std::round(pink.b * s_scene->ambient))};
    for (double d : {0.0, 20.0, 46.0}) {
        camera::RgbImage image;
        s_renderer->Render(pose, BallAt(d, 0, 42, camera::BallColour::PINK), image);
        EXPECT_TRUE(s_renderer->LastStats().ball_drawn);
        for (int y = 0; y < image.height; y += 7) {
            for (int x = 0; x < image.width; x += 7) {
                ASSERT_TRUE(Same(Pixel(image, x, y), dim)) << d << ": " << x << "," << y;
            }
        }
    }
}

TEST_F(RenderTest, BallBehindTheCameraIsNotDrawn) {
    const camera::CameraPose pose = camera::MakeCameraPose(0, 0, 150, 0, -10 * DEG, 0);
    camera::RgbImage image;
    s_renderer->Render(pose, BallAt(500, 0, 42, camera::BallColour::PINK), image);
    EXPECT_TRUE(s_renderer->LastStats().ball_drawn);
    const int drawn_with_ball = s_renderer->LastStats().objects_drawn;
    s_renderer->Render(pose, BallAt(-500, 0, 42, camera::BallColour::PINK), image);
    EXPECT_FALSE(s_renderer->LastStats().ball_drawn);
    EXPECT_EQ(s_renderer->LastStats().objects_drawn, drawn_with_ball - 1);
    // Nor is a robot behind the camera.
    camera::WorldState state;
    camera::RobotState robot;
    robot.x = -800;
    state.robots.push_back(robot);
    s_renderer->Render(pose, state, image);
    EXPECT_EQ(s_renderer->LastStats().robots_drawn, 0);
    state.robots[0].x = 800;
    s_renderer->Render(pose, state, image);
    EXPECT_EQ(s_renderer->LastStats().robots_drawn, 1);
}

// How the rows y0..y1 of `band` differ from those of `full`: `shaded`
// pixels within `shade` levels per channel (a colour interpolated across a
// triangle from slightly different window positions) or the colour of one of
// their neighbours there (a triangle's edge a rounding away); `other` pixels
// neither (where two faces touch, such as a goal's white frame and its
// yellow, the depth test's tie may go the other way).
struct Differences {
    int shaded = 0;
    int other = 0;
};
Differences CompareRows(const camera::RgbImage& full, const camera::RgbImage& band, int y0, int y1,
                        int shade = 6) {
    Differences d;
    for (int y = y0; y < y1; ++y) {
        for (int x = 0; x < full.width; ++x) {
            const camera::Rgb p = Pixel(band, x, y), f = Pixel(full, x, y);
            if (Same(p, f)) continue;
            bool explained = std::abs(p.r - f.r) <= shade && std::abs(p.g - f.g) <= shade &&
                             std::abs(p.b - f.b) <= shade;
            for (int dy = -1; dy <= 1; ++dy) {
                for (int dx = -1; dx <= 1; ++dx) {
                    const int nx = x + dx, ny = y + dy;
                    if (nx < 0 || ny < 0 || nx >= full.width || ny >= full.height) continue;
                    explained = explained || Same(p, Pixel(full, nx, ny));
                }
            }
            ++(explained ? d.shaded : d.other);
        }
    }
    return d;
}

TEST_F(RenderTest, BandRendersOnlyItsRows) {
    // A band is drawn into a buffer of its own height with the projection
    // moved to its rows: the same scene and the same pixel centres, so its
    // rows are the full frame's but for a few pixels that the different
    // arithmetic rounds otherwise (CompareRows); the rows outside it are
    // untouched.
    const camera::CameraPose pose = camera::MakeCameraPose(-1000, 200, 150, 0, -5 * DEG, 0);
    const camera::WorldState state = camera::LoadScenario(DATA + "scenarios/match_2v2.scenario");
    camera::RgbImage full;
    s_renderer->Render(pose, state, full);
    camera::RgbImage band(full.width, full.height);
    std::fill(band.rgb.begin(), band.rgb.end(), 0x11);
    s_renderer->RenderRows(pose, state, 108, 144, band);
    for (int y = 0; y < full.height; ++y) {
        if (y >= 108 && y < 144) continue;
        for (int x = 0; x < full.width * 3; ++x) ASSERT_EQ(band.Row(y)[x], 0x11) << "row " << y;
    }
    const Differences d = CompareRows(full, band, 108, 144);
    EXPECT_LE(d.shaded, 36 * full.width / 200);  // 0.5 %
    EXPECT_LE(d.other, 36 * full.width / 2000);  // 0.05 %
    // A whole frame in bands of every height from 1 to 13 rows.
    camera::RgbImage bands(full.width, full.height);
    for (int y0 = 0, rows = 1; y0 < full.height; y0 += rows, rows = rows % 13 + 1) {
        s_renderer->RenderRows(pose, state, y0, y0 + rows, bands);
    }
    const Differences all = CompareRows(full, bands, 0, full.height);
    EXPECT_LE(all.shaded, full.width * full.height / 200);
    EXPECT_LE(all.other, full.width * full.height / 2000);
    // An empty or out-of-range band changes nothing.
    camera::RgbImage before = band;
    s_renderer->RenderRows(pose, state, 200, 200, band);
    s_renderer->RenderRows(pose, state, 400, 500, band);
    EXPECT_EQ(before.rgb, band.rgb);
}

TEST_F(RenderTest, BandsOfHeightsTakingTurnsGiveTheirOwnPixels) {
    // Bands of 16 and 17 rows (buffers of 16 and 32 rows, a context each) in
    // turn, as a plan of 17 bands draws them: every band gives the pixels it
    // gave the first time, and the frame is the one drawn band after band of
    // one height.
    const camera::CameraPose pose = camera::MakeCameraPose(-1000, 200, 150, 0, -5 * DEG, 0);
    const camera::WorldState state = camera::LoadScenario(DATA + "scenarios/match_2v2.scenario");
    camera::RgbImage first(s_renderer->GetIntrinsics().width, s_renderer->GetIntrinsics().height);
    for (int round = 0; round < 3; ++round) {
        camera::RgbImage frame(first.width, first.height);
        for (int y0 = 0, rows = 16; y0 < frame.height; y0 += rows, rows = rows == 16 ? 17 : 16) {
            s_renderer->RenderRows(pose, state, y0, std::min(y0 + rows, frame.height), frame);
        }
        if (round == 0) {
            first = frame;
        } else {
            EXPECT_EQ(frame.rgb, first.rgb) << "round " << round;
        }
    }
    camera::RgbImage sixteens(first.width, first.height);
    for (int y0 = 0; y0 < first.height; y0 += 16) {
        s_renderer->RenderRows(pose, state, y0, y0 + 16, sixteens);
    }
    const Differences d = CompareRows(sixteens, first, 0, first.height);
    EXPECT_LE(d.shaded, first.width * first.height / 200);
    EXPECT_LE(d.other, first.width * first.height / 2000);
}

TEST_F(RenderTest, RenderersTakeTurnsInOneThread) {
    // Each renderer makes its own context current: two of them, used in
    // turn, give the images each gives alone.
    const camera::CameraPose pose = camera::MakeCameraPose(-1000, 0, 200, 0, -10 * DEG, 0);
    const camera::WorldState state = camera::LoadScenario(DATA + "scenarios/match_2v2.scenario");
    camera::RgbImage alone, small_alone;
    s_renderer->Render(pose, state, alone);
    camera::Renderer small(*s_scene, 176, 144);
    small.Render(pose, state, small_alone);
    EXPECT_EQ(small_alone.width, 176);
    camera::RgbImage again, small_again;
    s_renderer->Render(pose, state, again);
    small.Render(pose, state, small_again);
    EXPECT_EQ(alone.rgb, again.rgb);
    EXPECT_EQ(small_alone.rgb, small_again.rgb);
}

TEST_F(RenderTest, BackFacesCulledChangeAlmostNoPixel) {
    // The renderer skips the faces turned away from the camera; the reference
    // draws every face. Views of the field, the ball near and far, robots near
    // and far in both colours and the robot's own legs: the same pixels but
    // for a few on outlines, each the colour of a neighbour (CompareRows).
    camera::RenderOptions all_faces;
    all_faces.cull_back_faces = false;
    camera::Renderer reference(*s_scene, camera::SENSOR_WIDTH, camera::SENSOR_HEIGHT, all_faces);
    camera::WorldState kick_off;
    kick_off.has_ball = true;
    kick_off.ball.position[2] = 42;
    const double at[8][3] = {{-1000, 0, 0},    {-1900, 0, 0},   {-1200, 700, 0},
                             {-1200, -700, 0}, {1000, 0, 180},  {1900, 0, 180},
                             {-700, 150, 150}, {1200, -700, 180}};
    for (int i = 0; i < 8; ++i) {
        camera::RobotState r;
        r.team = i < 4 || i == 6 ? camera::Team::RED : camera::Team::BLUE;
        r.x = at[i][0];
        r.y = at[i][1];
        r.heading = at[i][2] * DEG;
        kick_off.robots.push_back(r);
    }
    camera::RobotState looking_down = kick_off.robots[0];
    looking_down.joints.tilt = -80 * DEG;
    looking_down.joints.pan = 30 * DEG;
    looking_down.joints.legs[0] = {30 * DEG, 10 * DEG, 30 * DEG};
    struct View {
        camera::CameraPose pose;
        camera::WorldState state;
    };
    const camera::WorldState pink = camera::LoadScenario(DATA + "scenarios/pink_ball.scenario");
    const camera::WorldState two = camera::LoadScenario(DATA + "scenarios/match_2v2.scenario");
    camera::WorldState down = kick_off;
    down.robots[0] = looking_down;
    const View views[] = {
        {camera::RobotCameraPose(pink.robots[0]), pink},
        {camera::MakeCameraPose(-1000, 200, 150, 0, -5 * DEG, 0), two},
        {camera::RobotCameraPose(kick_off.robots[0]), kick_off},
        {camera::RobotCameraPose(looking_down), down},
        {camera::MakeCameraPose(2200, -600, 300, 150 * DEG, -15 * DEG, 0), kick_off},
        {camera::MakeCameraPose(0, -300, 100, 90 * DEG, -10 * DEG, 0), kick_off},
    };
    int changed = 0, total = 0, robots = 0;
    for (const View& v : views) {
        camera::RgbImage culled, every;
        s_renderer->Render(v.pose, v.state, culled, &v == &views[2] || &v == &views[3] ? 0 : -1);
        robots += s_renderer->LastStats().robots_drawn;
        reference.Render(v.pose, v.state, every, &v == &views[2] || &v == &views[3] ? 0 : -1);
        const Differences d = CompareRows(every, culled, 0, every.height, 0);
        EXPECT_EQ(d.other, 0) << "view " << (&v - views);
        changed += d.shaded;
        total += every.width * every.height;
    }
    std::printf("back faces culled: %d of %d pixels changed, %d robots drawn\n", changed, total,
                robots);
    EXPECT_GE(robots, 12);
    EXPECT_LE(changed, total / 10000);  // 0.01 %
}

TEST(RobotCamera, HeadCameraFollowsTheJoints) {
    camera::RobotState robot;
    robot.joints = camera::JointAngles();  // all zero: both leg links hang down
    const double h = camera::BodyHeight(robot.joints);
    // Paw ball centre 69.5 + 65.2 (fore) or 66.3 (hind) below, plus its radius.
    EXPECT_NEAR(h, 69.5 + 66.28 + 13.0, 0.01);
    camera::CameraPose pose = camera::RobotCameraPose(robot);
    EXPECT_NEAR(pose.position[0], 75.0 + 66.6, 1e-9);
    EXPECT_NEAR(pose.position[2], h + 50.0 + 48.0, 1e-9);
    camera::Vec3d forward = camera::CameraToField(pose, {0, 0, 1});
    EXPECT_NEAR(forward.x, 1.0, 1e-12);
    // Tilt up, pan left, heading: the optical axis turns with them.
    robot.joints.tilt = 30 * DEG;
    forward = camera::CameraToField(camera::RobotCameraPose(robot), {0, 0, 1});
    EXPECT_NEAR(forward.z, std::sin(30 * DEG), 1e-12);
    robot.joints.tilt = 0;
    robot.joints.pan = 90 * DEG;
    forward = camera::CameraToField(camera::RobotCameraPose(robot), {0, 0, 1});
    EXPECT_NEAR(forward.y, 1.0, 1e-12);
    robot.joints.pan = 0;
    robot.heading = 180 * DEG;
    forward = camera::CameraToField(camera::RobotCameraPose(robot), {0, 0, 1});
    EXPECT_NEAR(forward.x, -1.0, 1e-12);
    // Roll lifts the head's left side: image right (camera x) turns down.
    robot.heading = 0;
    robot.joints.roll = 20 * DEG;
    const camera::Vec3d right = camera::CameraToField(camera::RobotCameraPose(robot), {1, 0, 0});
    EXPECT_NEAR(right.z, -std::sin(20 * DEG), 1e-12);
}

TEST(RobotCamera, DefaultPoseIsTheLevelCamera) {
    const camera::CameraPose level;
    const camera::CameraPose made = camera::MakeCameraPose(0, 0, 0, 0, 0, 0);
    for (int i = 0; i < 9; ++i) EXPECT_NEAR(level.rotation[i], made.rotation[i], 1e-12);
}

TEST_F(RenderTest, OwnBodyInViewLookingDown) {
    // The robot's own body is drawn, its head not (the camera sits in its
    // face). Looking ahead it sees nothing of itself; with the head turned
    // 30 deg left and tilted fully down it sees its left fore leg reaching
    // forward, in its team's colour, as a real ERS-210 sees its paw.
    camera::WorldState state;
    camera::RobotState robot;
    robot.team = camera::Team::BLUE;
    state.robots.push_back(robot);
    auto blue_pixels = [&](const camera::RobotState& r) {
        state.robots[0] = r;
        camera::RgbImage image;
        s_renderer->Render(camera::RobotCameraPose(r), state, image, 0);
        int n = 0;
        for (int y = 0; y < image.height; ++y) {
            for (int x = 0; x < image.width; ++x) {
                const camera::Rgb p = Pixel(image, x, y);
                if (p.b > 2 * p.r && p.b > 2 * p.g) ++n;  // any shade of the uniform
            }
        }
        return n;
    };
    EXPECT_EQ(blue_pixels(robot), 0);
    robot.joints.tilt = -80 * DEG;
    robot.joints.pan = 30 * DEG;
    robot.joints.legs[0] = {30 * DEG, 10 * DEG, 30 * DEG};
    robot.joints.legs[2] = {30 * DEG, 10 * DEG, 30 * DEG};
    const int n = blue_pixels(robot);
    EXPECT_GT(n, 5000);
    EXPECT_LT(n, camera::SENSOR_WIDTH * camera::SENSOR_HEIGHT / 2);
    EXPECT_EQ(s_renderer->LastStats().robots_drawn, 1);
}

}  // namespace
