// The scene as the ERS-210's camera sees it: OSMesa renders the field, the
// ball and the robots offscreen (no display) from a CameraPose into an
// RgbImage, the whole frame or a band of rows.
//
// The camera is an ideal pinhole with the ERS-210's field of view, 57.6 deg
// across and 47.8 deg down (Sony's ERS-210 specification, the paper's
// figures). 352 / 288 is not tan(28.8 deg) / tan(23.9 deg), so the focal
// lengths across and down differ (fx = 320.1, fy = 325.0 px at 352 x 288)
// and both angles are met exactly. Lens distortion, blur, noise and line
// exposure belong to the CMOS model, which works on this renderer's images.
//
// Lighting is one directional light from the scene file plus ambient,
// evaluated per vertex when the geometry is built (the light is fixed in
// the field and nothing turns the ball's shading), so an unlit material
// seen face-on to the light shows its colour from the scene file.
//
// There is no anti-aliasing: a pixel takes the colour of the surface at its
// centre, so a line thinner than a pixel far away breaks into dashes; the
// CMOS model's blur is where the real lens's smoothing belongs.
//
// OSMesa through Mesa's llvmpipe: a renderer sets LP_NUM_THREADS=0 (one
// thread, rasterising in the caller) unless the environment sets it first;
// Mesa reads it once, when the first context of the process is made.
#pragma once

#include <memory>

#include "camera/image.h"
#include "camera/scene.h"

namespace camera {

constexpr double FOV_ACROSS_DEG = 57.6;
constexpr double FOV_DOWN_DEG = 47.8;

// Pinhole intrinsics in pixels: u = cx + fx * X / Z, v = cy + fy * Y / Z for
// a camera-frame point (X right, Y down, Z forward), with pixel (i, j)
// covering u in [i, i + 1) and v in [j, j + 1): the image centre is the
// corner shared by the four middle pixels.
struct Intrinsics {
    int width = SENSOR_WIDTH;
    int height = SENSOR_HEIGHT;
    double fx = 0.0;
    double fy = 0.0;
    double cx = 0.0;
    double cy = 0.0;
};

// The ERS-210's field of view at this image size.
Intrinsics Ers210Intrinsics(int width = SENSOR_WIDTH, int height = SENSOR_HEIGHT);

// What the last render drew. The field's static shapes (boxes, cylinders,
// rings), the ball and each robot count as one object each; an object whose
// bounding sphere lies outside the view (or outside the rendered band) is
// culled, not drawn.
struct RenderStats {
    int objects_drawn = 0;
    int objects_culled = 0;
    bool ball_drawn = false;
    int robots_drawn = 0;
    // The last call asked for the same rows from an equal pose and own robot
    // as the call before it, and the ball and every robot in those rows then
    // or now were where they were (what lies outside the rows adds no pixel
    // and may have moved): the context's colour buffer still held the rows,
    // so nothing was drawn and the other counts are those of that earlier
    // draw. A still camera renders once while nothing in its view moves.
    bool reused = false;
};

// How much of the scene a renderer draws. The defaults are the emulator's;
// the others give the reference the tests and benchmarks compare against.
struct RenderOptions {
    // Skip the faces of the field's shapes, the ball and the robots that are
    // turned away from the camera. Each shape is closed (or, the field's
    // flat rings, seen from above only), so its front faces hide its back
    // ones: the pixels are those of drawing both but for a few on a shape's
    // outline, where a back face's depth rounds level with the front's
    // (RenderTest.BackFacesCulledChangeAlmostNoPixel).
    bool cull_back_faces = true;
};

// A renderer owns its OSMesa context (with a framebuffer object for each
// height of band buffer, made on first use) and is used from one thread at a
// time; several renderers may take turns in one thread (each call makes its
// own context current).
class Renderer {
public:
    // Makes the OSMesa context and uploads the field's static geometry once.
    // Throws std::runtime_error if OSMesa cannot make a context (so may a
    // band of a new height, the first time, if it cannot make its buffer).
    explicit Renderer(const FieldScene& scene, int width = SENSOR_WIDTH,
                      int height = SENSOR_HEIGHT, const RenderOptions& options = {});
    ~Renderer();
    Renderer(const Renderer&) = delete;
    Renderer& operator=(const Renderer&) = delete;

    // Renders the whole image. `own_robot` is the index in state.robots of
    // the robot whose head holds the camera, or -1: that robot's head is not
    // drawn (the camera sits in its face), its body and legs are, so a
    // camera tilted down sees the robot's own chest and fore legs as the
    // real ERS-210 does. A ball closer to the lens than its radius plus 5 mm
    // (the near plane) covers it: every pixel takes the ball's colour at
    // ambient light. `out` is resized to the renderer's size if needed.
    void Render(const CameraPose& pose, const WorldState& state, RgbImage& out, int own_robot = -1);

    // Renders only rows [row_begin, row_end) (top row 0) of the image into
    // the same rows of `out`, leaving its other rows untouched: the CMOS
    // model's line exposure renders each band of rows from the pose and
    // state at that band's exposure time. The rows are clamped to the image;
    // an empty band draws nothing. `out` must be the renderer's size (it is
    // resized, losing its rows, if not). A call whose band, pose and own
    // robot equal the last call's, with nothing moved in the band, reads the
    // rows back without drawing them again (RenderStats::reused): the pixels
    // are the same.
    void RenderRows(const CameraPose& pose, const WorldState& state, int row_begin, int row_end,
                    RgbImage& out, int own_robot = -1);

    const RenderStats& LastStats() const;
    const Intrinsics& GetIntrinsics() const;
    const FieldScene& Scene() const;
    // OpenGL's GL_RENDERER string, e.g. "llvmpipe (LLVM 15.0.6, 256 bits)".
    const char* DriverName() const;

private:
    struct Impl;
    std::unique_ptr<Impl> m_impl;
};

}  // namespace camera
