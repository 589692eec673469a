// The OSMesa renderer: one context with a framebuffer object per
// colour-buffer height it draws bands into, the field's shapes in one display
// list each, the ball as two prebuilt spheres (orange and pink), the robots
// built from their joint angles when these change; the faces turned away from
// the camera culled.
#include "camera/renderer.h"

#define GL_GLEXT_PROTOTYPES 1
#include <GL/osmesa.h>
#include <GL/gl.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdlib>
#include <stdexcept>
#include <vector>

#if defined(__GNUC__) && defined(__x86_64__)
#include <immintrin.h>
#endif

#include <glm/glm.hpp>
#include <glm/gtc/type_ptr.hpp>

#include "camera/pose.h"
#include "camera/robot.h"

namespace camera {

namespace {

constexpr double PI = 3.14159265358979323846;
// Near enough for a ball the camera almost touches, far enough for a 24-bit
// depth buffer to keep 1 mm lines off the carpet across the field (0.3 mm
// resolution at 5 m).
constexpr double NEAR_MM = 5.0;
constexpr double FAR_MM = 20000.0;
constexpr int CYLINDER_SEGMENTS = 32;
constexpr int RING_SEGMENTS = 64;
constexpr int SPHERE_STACKS = 16;
constexpr int SPHERE_SLICES = 24;

struct Vertex {
    float x, y, z;
    std::uint8_t r, g, b, a;
};

// Triangles with their colours already lit.
class Mesh {
public:
    Mesh(const FieldScene& scene) : m_scene(scene) {}

    std::vector<Vertex> vertices;

    Vertex Lit(const Vec3d& p, const Vec3d& n, const Rgb& c) const {
        const double d = n.x * m_scene.light[0] + n.y * m_scene.light[1] + n.z * m_scene.light[2];
        const double s = m_scene.ambient + (1.0 - m_scene.ambient) * std::max(0.0, d);
        auto ch = [s](std::uint8_t v) {
            return static_cast<std::uint8_t>(std::min(255.0, std::round(v * s)));
        };
        return {static_cast<float>(p.x),
                static_cast<float>(p.y),
                static_cast<float>(p.z),
                ch(c.r),
                ch(c.g),
                ch(c.b),
                255};
    }
    // A triangle wound counter-clockwise seen from the side `outward`
    // points to (OpenGL's front face), whichever order its corners come in:
    // every shape is closed or seen from one side only, so the renderer
    // culls the faces turned away from the camera.
    void Triangle(const Vertex& a, const Vertex& b, const Vertex& c, const Vec3d& outward) {
        const double ux = b.x - a.x, uy = b.y - a.y, uz = b.z - a.z;
        const double vx = c.x - a.x, vy = c.y - a.y, vz = c.z - a.z;
        const double facing = (uy * vz - uz * vy) * outward.x + (uz * vx - ux * vz) * outward.y +
                              (ux * vy - uy * vx) * outward.z;
        vertices.push_back(a);
        vertices.push_back(facing < 0.0 ? c : b);
        vertices.push_back(facing < 0.0 ? b : c);
    }
    // A flat quad a b c d (either winding), its front on the side of n.
    void Quad(const Vec3d& a, const Vec3d& b, const Vec3d& c, const Vec3d& d, const Vec3d& n,
              const Rgb& colour) {
        const Vertex va = Lit(a, n, colour), vb = Lit(b, n, colour), vc = Lit(c, n, colour),
                     vd = Lit(d, n, colour);
        Triangle(va, vb, vc, n);
        Triangle(va, vc, vd, n);
    }
    void OrientedBoxFaces(const OrientedBox& box, const Rgb& colour) {
        for (int axis = 0; axis < 3; ++axis) {
            const Vec3d& n0 = box.axis[axis];
            const Vec3d& u = box.axis[(axis + 1) % 3];
            const Vec3d& v = box.axis[(axis + 2) % 3];
            const double hu = box.half[(axis + 1) % 3], hv = box.half[(axis + 2) % 3];
            for (double side : {-1.0, 1.0}) {
                const double h = box.half[axis] * side;
                const Vec3d c{box.centre.x + n0.x * h, box.centre.y + n0.y * h,
                              box.centre.z + n0.z * h};
                auto corner = [&](double a, double b) {
                    return Vec3d{c.x + u.x * hu * a + v.x * hv * b,
                                 c.y + u.y * hu * a + v.y * hv * b,
                                 c.z + u.z * hu * a + v.z * hv * b};
                };
                Quad(corner(-1, -1), corner(1, -1), corner(1, 1), corner(-1, 1),
                     {n0.x * side, n0.y * side, n0.z * side}, colour);
            }
        }
    }
    void AxisBox(const Box& b, const Rgb& colour) {
        OrientedBox box;
        box.centre = {(b.lo[0] + b.hi[0]) / 2, (b.lo[1] + b.hi[1]) / 2, (b.lo[2] + b.hi[2]) / 2};
        box.axis[0] = {1, 0, 0};
        box.axis[1] = {0, 1, 0};
        box.axis[2] = {0, 0, 1};
        for (int i = 0; i < 3; ++i) box.half[i] = (b.hi[i] - b.lo[i]) / 2;
        OrientedBoxFaces(box, colour);
    }
    void UprightCylinder(const Cylinder& c, const Rgb& colour) {
        for (int i = 0; i < CYLINDER_SEGMENTS; ++i) {
            const double a0 = 2 * PI * i / CYLINDER_SEGMENTS;
            const double a1 = 2 * PI * (i + 1) / CYLINDER_SEGMENTS;
            const Vec3d n0{std::cos(a0), std::sin(a0), 0}, n1{std::cos(a1), std::sin(a1), 0};
            const Vec3d b0{c.x + c.radius * n0.x, c.y + c.radius * n0.y, c.z0};
            const Vec3d b1{c.x + c.radius * n1.x, c.y + c.radius * n1.y, c.z0};
            const Vec3d t0{b0.x, b0.y, c.z1}, t1{b1.x, b1.y, c.z1};
            const Vertex vb0 = Lit(b0, n0, colour), vb1 = Lit(b1, n1, colour),
                         vt0 = Lit(t0, n0, colour), vt1 = Lit(t1, n1, colour);
            const Vec3d side{n0.x + n1.x, n0.y + n1.y, 0};
            Triangle(vb0, vb1, vt1, side);
            Triangle(vb0, vt1, vt0, side);
            Triangle(Lit({c.x, c.y, c.z1}, {0, 0, 1}, colour), Lit(t0, {0, 0, 1}, colour),
                     Lit(t1, {0, 0, 1}, colour), {0, 0, 1});
            Triangle(Lit({c.x, c.y, c.z0}, {0, 0, -1}, colour), Lit(b0, {0, 0, -1}, colour),
                     Lit(b1, {0, 0, -1}, colour), {0, 0, -1});
        }
    }
    void FlatRing(const Ring& r, const Rgb& colour) {
        for (int i = 0; i < RING_SEGMENTS; ++i) {
            const double a0 = 2 * PI * i / RING_SEGMENTS, a1 = 2 * PI * (i + 1) / RING_SEGMENTS;
            auto at = [&](double a, double rad) {
                return Vec3d{r.x + rad * std::cos(a), r.y + rad * std::sin(a), r.z};
            };
            Quad(at(a0, r.inner), at(a0, r.outer), at(a1, r.outer), at(a1, r.inner), {0, 0, 1},
                 colour);
        }
    }
    // A unit sphere at the origin, lit as it will stand in the field (only
    // moved and scaled, never turned).
    void UnitSphere(const Rgb& colour) {
        auto at = [](int stack, int slice) {
            const double th = PI * stack / SPHERE_STACKS;
            const double ph = 2 * PI * slice / SPHERE_SLICES;
            return Vec3d{std::sin(th) * std::cos(ph), std::sin(th) * std::sin(ph), std::cos(th)};
        };
        for (int i = 0; i < SPHERE_STACKS; ++i) {
            for (int j = 0; j < SPHERE_SLICES; ++j) {
                const Vec3d a = at(i, j), b = at(i + 1, j), c = at(i + 1, j + 1), d = at(i, j + 1);
                const Vertex va = Lit(a, a, colour), vb = Lit(b, b, colour), vc = Lit(c, c, colour),
                             vd = Lit(d, d, colour);
                const Vec3d out{a.x + b.x + c.x + d.x, a.y + b.y + c.y + d.y,
                                a.z + b.z + c.z + d.z};
                Triangle(va, vb, vc, out);
                Triangle(va, vc, vd, out);
            }
        }
    }

private:
    const FieldScene& m_scene;
};

void DrawVertices(const std::vector<Vertex>& v) {
    if (v.empty()) return;
    glVertexPointer(3, GL_FLOAT, sizeof(Vertex), &v[0].x);
    glColorPointer(4, GL_UNSIGNED_BYTE, sizeof(Vertex), &v[0].r);
    glDrawArrays(GL_TRIANGLES, 0, static_cast<GLsizei>(v.size()));
}

GLuint CompileList(const std::vector<Vertex>& v) {
    const GLuint list = glGenLists(1);
    glNewList(list, GL_COMPILE);
    DrawVertices(v);
    glEndList();
    return list;
}

// A static shape: its display list and a sphere around it for culling.
struct StaticObject {
    GLuint list = 0;
    Vec3d centre;
    double radius = 0.0;
};

// A robot's triangles as last built, and what they were built from.
struct PosedRobot {
    bool valid = false;
    bool own = false;
    RobotState robot;
    std::vector<Vertex> vertices;
    Vec3d bound_centre;
    double bound_radius = 0.0;
    std::vector<std::pair<Vec3d, double>> boxes;  // a sphere round each box drawn
};

bool SameRobot(const RobotState& a, const RobotState& b) {
    return a.team == b.team && a.x == b.x && a.y == b.y && a.heading == b.heading &&
           a.joints.tilt == b.joints.tilt && a.joints.pan == b.joints.pan &&
           a.joints.roll == b.joints.roll && a.joints.legs == b.joints.legs;
}

// Draws by every renderer of the process: a band is reused only if no
// renderer has drawn since (Mesa may keep one framebuffer for all contexts
// of one size, so another renderer's draw can overwrite this one's rows).
std::atomic<std::uint64_t> g_draws{0};

void RgbaToRgbScalar(const std::uint8_t* src, std::uint8_t* dst, int from, int width) {
    for (int x = from; x < width; ++x) {
        dst[3 * x + 0] = src[4 * x + 0];
        dst[3 * x + 1] = src[4 * x + 1];
        dst[3 * x + 2] = src[4 * x + 2];
    }
}

#if defined(__GNUC__) && defined(__x86_64__)
// Four pixels a step with one byte shuffle; the 16-byte store writes 4 bytes
// past the step's 12, which the next step overwrites, so the loop stops while
// a whole step still fits the row.
__attribute__((target("ssse3"))) void RgbaToRgbSsse3(const std::uint8_t* src, std::uint8_t* dst,
                                                     int width) {
    const __m128i pick = _mm_setr_epi8(0, 1, 2, 4, 5, 6, 8, 9, 10, 12, 13, 14, -1, -1, -1, -1);
    int x = 0;
    for (; x + 6 <= width; x += 4) {
        const __m128i v = _mm_loadu_si128(reinterpret_cast<const __m128i*>(src + 4 * x));
        _mm_storeu_si128(reinterpret_cast<__m128i*>(dst + 3 * x), _mm_shuffle_epi8(v, pick));
    }
    RgbaToRgbScalar(src, dst, x, width);
}
#endif

// One row of RGBA to RGB.
void RgbaToRgb(const std::uint8_t* src, std::uint8_t* dst, int width) {
#if defined(__GNUC__) && defined(__x86_64__)
    static const bool ssse3 = __builtin_cpu_supports("ssse3");
    if (ssse3) {
        RgbaToRgbSsse3(src, dst, width);
        return;
    }
#endif
    RgbaToRgbScalar(src, dst, 0, width);
}

// The height of the colour buffer a band of `rows` rows is drawn into: the
// next power of two, or the whole image. A few sizes serve every band plan,
// each a framebuffer object of the renderer's one context (making a context
// current with another height makes llvmpipe build its framebuffer anew: it
// cost a Chaser in a 4 v 4 a fifth of its CPU, bands of 16 and 17 rows
// taking turns; a context per height compiled every shader once per context,
// 0.1 s of a robot's boot), and a small buffer is cleared, rasterised and
// read back whole. Nothing under 16 rows: clearing 16 rows instead of 4
// costs nothing.
int BandBufferHeight(int rows, int height) {
    int h = 16;
    while (h < rows) h *= 2;
    return h >= height ? height : h;
}

StaticObject Bounded(const std::vector<Vertex>& v) {
    StaticObject o;
    if (v.empty()) return o;
    double lo[3] = {1e30, 1e30, 1e30}, hi[3] = {-1e30, -1e30, -1e30};
    for (const Vertex& p : v) {
        const double c[3] = {p.x, p.y, p.z};
        for (int i = 0; i < 3; ++i) {
            lo[i] = std::min(lo[i], c[i]);
            hi[i] = std::max(hi[i], c[i]);
        }
    }
    o.centre = {(lo[0] + hi[0]) / 2, (lo[1] + hi[1]) / 2, (lo[2] + hi[2]) / 2};
    const double dx = hi[0] - lo[0], dy = hi[1] - lo[1], dz = hi[2] - lo[2];
    o.radius = std::sqrt(dx * dx + dy * dy + dz * dz) / 2;
    o.list = CompileList(v);
    return o;
}

}  // namespace

Intrinsics Ers210Intrinsics(int width, int height) {
    Intrinsics k;
    k.width = width;
    k.height = height;
    k.cx = width / 2.0;
    k.cy = height / 2.0;
    k.fx = k.cx / std::tan(FOV_ACROSS_DEG / 2 * PI / 180.0);
    k.fy = k.cy / std::tan(FOV_DOWN_DEG / 2 * PI / 180.0);
    return k;
}

struct Renderer::Impl {
    FieldScene scene;
    Intrinsics k;
    RenderOptions options;
    // The one context, its window-system framebuffer the whole image's
    // size, and a framebuffer object for each band buffer height, made as
    // bands need them.
    OSMesaContext context = nullptr;
    struct Target {
        int height = 0;
        GLuint framebuffer = 0, colour = 0, depth = 0;
    };
    std::vector<Target> targets;
    GLuint bound = 0;                    // the framebuffer bound in the context
    std::vector<std::uint8_t> buffer;    // OSMesa's RGBA colour buffer
    int buffer_height = 0;               // the buffer height of the band being drawn
    std::vector<std::uint8_t> readback;  // rows read back, bottom row first
    std::vector<StaticObject> statics;
    GLuint ball_lists[2] = {0, 0};  // orange, pink
    std::vector<Vertex> robot_vertices;  // the robots drawn in the band
    std::vector<PosedRobot> figures;      // each robot's last triangles
    RenderStats stats;
    const char* driver = "";
    // The inputs of the last band drawn, for ReusesLast().
    bool last_valid = false;
    std::uint64_t last_draw = 0;
    CameraPose last_pose;
    WorldState last_state;
    bool last_ball_drawn = false;
    std::vector<bool> last_robots_drawn;  // per robot of last_state
    int last_own = -1, last_begin = 0, last_end = 0;

    // Whether the colour buffer already holds exactly this band drawn from
    // these inputs: the last draw was the same band from an equal pose and
    // own robot, no renderer has drawn since, and the ball and every robot
    // that is in the band now or was then are where they were (one in
    // neither adds no pixel: a Goalie watching a still ball while the others
    // run behind it draws once).
    bool ReusesLast(const CameraPose& pose, const WorldState& state, int row_begin, int row_end,
                    int own_robot) {
        if (!last_valid || last_draw != g_draws.load() || row_begin != last_begin ||
            row_end != last_end || own_robot != last_own) {
            return false;
        }
        if (!std::equal(pose.position, pose.position + 3, last_pose.position) ||
            !std::equal(pose.rotation, pose.rotation + 9, last_pose.rotation)) {
            return false;
        }
        if ((last_ball_drawn || BallInBand(pose, state, row_begin, row_end)) &&
            (state.has_ball != last_state.has_ball ||
             (state.has_ball && (state.ball.colour != last_state.ball.colour ||
                                 !std::equal(state.ball.position, state.ball.position + 3,
                                             last_state.ball.position))))) {
            return false;
        }
        if (state.robots.size() != last_state.robots.size()) return false;
        for (std::size_t i = 0; i < state.robots.size(); ++i) {
            const RobotState &a = state.robots[i], &b = last_state.robots[i];
            if (SameRobot(a, b)) continue;
            if (last_robots_drawn[i]) return false;
            if (InBand(pose, Posed(i, a, static_cast<int>(i) == own_robot), row_begin, row_end)) {
                return false;
            }
        }
        return true;
    }
    // Whether the ball covers the lens or lies in the band.
    bool BallInBand(const CameraPose& pose, const WorldState& state, int row_begin,
                    int row_end) const {
        if (!state.has_ball) return false;
        const Vec3d c{state.ball.position[0], state.ball.position[1], state.ball.position[2]};
        return LensInBall(pose, state.ball) ||
               Visible(pose, c, scene.ball_radius, row_begin, row_end);
    }
    void Remember(const CameraPose& pose, const WorldState& state, int row_begin, int row_end,
                  int own_robot) {
        last_valid = true;
        last_draw = g_draws.load();
        last_pose = pose;
        last_state = state;
        last_own = own_robot;
        last_begin = row_begin;
        last_end = row_end;
    }

    // Makes the context current, drawing into a colour buffer `height` rows
    // high: the window-system one for the whole image (OSMesa only writes
    // the user memory on glFinish, which is never called: the rows are read
    // with glReadPixels), a framebuffer object for a band.
    void MakeCurrent(int height) {
        if (OSMesaGetCurrentContext() != context &&
            !OSMesaMakeCurrent(context, buffer.data(), GL_UNSIGNED_BYTE, k.width, k.height)) {
            throw std::runtime_error("OSMesaMakeCurrent failed");
        }
        const GLuint framebuffer = height == k.height ? 0 : TargetOf(height).framebuffer;
        if (framebuffer != bound) {
            glBindFramebuffer(GL_FRAMEBUFFER, framebuffer);
            bound = framebuffer;
        }
    }

    // The framebuffer object of `height` rows (RGBA and a 24-bit depth
    // buffer, as the window-system one), made the first time it is asked for.
    const Target& TargetOf(int height) {
        for (const Target& t : targets) {
            if (t.height == height) return t;
        }
        Target t;
        t.height = height;
        glGenFramebuffers(1, &t.framebuffer);
        glGenRenderbuffers(1, &t.colour);
        glGenRenderbuffers(1, &t.depth);
        glBindRenderbuffer(GL_RENDERBUFFER, t.colour);
        glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, k.width, height);
        glBindRenderbuffer(GL_RENDERBUFFER, t.depth);
        glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT24, k.width, height);
        glBindFramebuffer(GL_FRAMEBUFFER, t.framebuffer);
        glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, t.colour);
        glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, t.depth);
        const GLenum status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
        glBindFramebuffer(GL_FRAMEBUFFER, bound);
        if (status != GL_FRAMEBUFFER_COMPLETE) {
            throw std::runtime_error("OSMesa cannot make a framebuffer object for a band");
        }
        targets.push_back(t);
        return targets.back();
    }

    // The context, current, with the state every draw assumes.
    void NewContext() {
        const int attribs[] = {OSMESA_FORMAT,
                               OSMESA_RGBA,
                               OSMESA_DEPTH_BITS,
                               24,
                               OSMESA_STENCIL_BITS,
                               0,
                               OSMESA_ACCUM_BITS,
                               0,
                               OSMESA_PROFILE,
                               OSMESA_COMPAT_PROFILE,
                               OSMESA_CONTEXT_MAJOR_VERSION,
                               2,
                               OSMESA_CONTEXT_MINOR_VERSION,
                               1,
                               0};
        context = OSMesaCreateContextAttribs(attribs, nullptr);
        if (context == nullptr) throw std::runtime_error("OSMesa cannot make a GL 2.1 context");
        MakeCurrent(k.height);
        glEnable(GL_DEPTH_TEST);
        glDepthFunc(GL_LEQUAL);
        glDisable(GL_LIGHTING);
        // Every triangle is wound counter-clockwise seen from outside its
        // shape (Mesh::Triangle): the faces turned away are hidden behind
        // the shape's front ones, and skipping them halves what llvmpipe
        // sets up and rasterises.
        if (options.cull_back_faces) {
            glEnable(GL_CULL_FACE);
            glCullFace(GL_BACK);
            glFrontFace(GL_CCW);
        } else {
            glDisable(GL_CULL_FACE);
        }
        glShadeModel(GL_SMOOTH);
        glEnableClientState(GL_VERTEX_ARRAY);
        glEnableClientState(GL_COLOR_ARRAY);
        glPixelStorei(GL_PACK_ALIGNMENT, 1);
    }

    // Robot i's triangles, built again only when its pose, team or ownership
    // changed since the last band (the other robots stand still through a
    // frame's bands).
    const PosedRobot& Posed(std::size_t i, const RobotState& robot, bool own) {
        if (figures.size() <= i) figures.resize(i + 1);
        PosedRobot& f = figures[i];
        if (f.valid && f.own == own && SameRobot(f.robot, robot)) return f;
        const RobotFigure fig = PoseRobot(robot);
        const Rgb colour =
            scene.materials[scene.FindMaterial(robot.team == Team::RED ? ROBOT_RED : ROBOT_BLUE)]
                .colour;
        Mesh mesh(scene);
        f.boxes.clear();
        for (std::size_t b = 0; b < fig.boxes.size(); ++b) {
            if (own && fig.parts[b] == RobotPart::HEAD) continue;
            const OrientedBox& box = fig.boxes[b];
            mesh.OrientedBoxFaces(box, colour);
            f.boxes.emplace_back(box.centre, std::sqrt(box.half[0] * box.half[0] +
                                                       box.half[1] * box.half[1] +
                                                       box.half[2] * box.half[2]));
        }
        f.vertices.swap(mesh.vertices);
        f.bound_centre = fig.bound_centre;
        f.bound_radius = fig.bound_radius;
        f.robot = robot;
        f.own = own;
        f.valid = true;
        return f;
    }

    // Whether a robot may add pixels to the band: its bounding sphere and
    // the sphere of one of its boxes in view (the robot whose head holds the
    // camera has the camera inside its bounding sphere, and mostly none of
    // its body in view).
    bool InBand(const CameraPose& pose, const PosedRobot& figure, int row_begin,
                int row_end) const {
        if (!Visible(pose, figure.bound_centre, figure.bound_radius, row_begin, row_end)) {
            return false;
        }
        for (const auto& [centre, radius] : figure.boxes) {
            if (Visible(pose, centre, radius, row_begin, row_end)) return true;
        }
        return false;
    }

    // Is a sphere (field frame) inside the view of rows [row_begin, row_end)?
    bool Visible(const CameraPose& pose, const Vec3d& centre, double radius, int row_begin,
                 int row_end) const {
        const Vec3d c = FieldPointToCamera(pose, centre);
        if (c.z + radius < NEAR_MM || c.z - radius > FAR_MM) return false;
        const double left = k.cx / k.fx, right = (k.width - k.cx) / k.fx;
        const double top = (k.cy - row_begin) / k.fy, bottom = (row_end - k.cy) / k.fy;
        auto beyond = [&](double coord, double tan_half) {
            // Distance from the plane coord = tan_half * Z, outward positive.
            return (coord - tan_half * c.z) / std::sqrt(1 + tan_half * tan_half) > radius;
        };
        if (beyond(c.x, right) || beyond(-c.x, left)) return false;
        if (beyond(c.y, bottom) || beyond(-c.y, top)) return false;
        return true;
    }

    bool LensInBall(const CameraPose& pose, const BallState& ball) const {
        const double dx = ball.position[0] - pose.position[0];
        const double dy = ball.position[1] - pose.position[1];
        const double dz = ball.position[2] - pose.position[2];
        return std::sqrt(dx * dx + dy * dy + dz * dz) < scene.ball_radius + NEAR_MM;
    }

    void Draw(const CameraPose& pose, const WorldState& state, int row_begin, int row_end,
              int own_robot) {
        // The band is drawn into the top `rows` rows of a buffer of
        // buffer_height rows (OpenGL counts rows from the bottom), the
        // projection shifted and scaled so that the band's image rows land
        // there; the buffer's rows below the band are not read.
        buffer_height = BandBufferHeight(row_end - row_begin, k.height);
        MakeCurrent(buffer_height);
        ++g_draws;
        stats = RenderStats();
        glViewport(0, 0, k.width, buffer_height);
        glDisable(GL_SCISSOR_TEST);
        Rgb bg = scene.background;
        const bool lens_covered = state.has_ball && LensInBall(pose, state.ball);
        if (lens_covered) {
            // The ball touches or holds the lens: no part of it lies beyond
            // the near plane to draw, and the real camera would see the
            // ball's shadowed surface all over. Every pixel takes the ball's
            // colour at ambient light; nothing else is drawn.
            const Rgb c = scene
                              .materials[scene.FindMaterial(
                                  state.ball.colour == BallColour::PINK ? BALL_PINK : BALL_ORANGE)]
                              .colour;
            auto dim = [this](std::uint8_t v) {
                return static_cast<std::uint8_t>(std::round(v * scene.ambient));
            };
            bg = {dim(c.r), dim(c.g), dim(c.b)};
        }
        glClearColor(bg.r / 255.0f, bg.g / 255.0f, bg.b / 255.0f, 1.0f);
        // The whole buffer is cleared (Mesa's fast clear; a scissored clear
        // is drawn as a quad), then the scissor keeps the drawing to the
        // band's rows at its top.
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        last_robots_drawn.assign(state.robots.size(), false);
        last_ball_drawn = lens_covered;
        if (lens_covered) {
            stats.ball_drawn = true;
            stats.objects_drawn = 1;
            return;
        }
        const int rows = row_end - row_begin;
        if (rows < buffer_height) {
            glEnable(GL_SCISSOR_TEST);
            glScissor(0, buffer_height - rows, k.width, rows);
        }

        // Projection from the pinhole (see Intrinsics), into GL's eye frame
        // (x right, y up, looking along -z).
        const double w = k.width, h = k.height;
        glm::dmat4 proj(0.0);
        proj[0][0] = 2 * k.fx / w;
        proj[2][0] = (w - 2 * k.cx) / w;
        proj[1][1] = 2 * k.fy / h;
        proj[2][1] = (2 * k.cy - h) / h;
        proj[2][2] = -(FAR_MM + NEAR_MM) / (FAR_MM - NEAR_MM);
        proj[3][2] = -2 * FAR_MM * NEAR_MM / (FAR_MM - NEAR_MM);
        proj[2][3] = -1.0;
        if (buffer_height != k.height) {
            // Window y in the full image (from the bottom) minus `off` is
            // window y in the buffer: NDC y scaled by h / buffer_height and
            // moved to match.
            const double bh = buffer_height;
            const double off = h - bh - row_begin;
            glm::dmat4 band(1.0);
            band[1][1] = h / bh;
            band[3][1] = (h - 2 * off) / bh - 1;
            proj = band * proj;
        }
        glMatrixMode(GL_PROJECTION);
        glLoadMatrixd(glm::value_ptr(proj));

        // View: field to camera frame, then camera (y down, z forward) to
        // GL eye (y up, z backward).
        glm::dmat4 view(1.0);
        const Vec3d ax[3] = {CameraToField(pose, {1, 0, 0}), CameraToField(pose, {0, 1, 0}),
                             CameraToField(pose, {0, 0, 1})};
        const double flip[3] = {1.0, -1.0, -1.0};
        for (int r = 0; r < 3; ++r) {
            view[0][r] = flip[r] * ax[r].x;
            view[1][r] = flip[r] * ax[r].y;
            view[2][r] = flip[r] * ax[r].z;
            view[3][r] = -flip[r] * (ax[r].x * pose.position[0] + ax[r].y * pose.position[1] +
                                     ax[r].z * pose.position[2]);
        }
        glMatrixMode(GL_MODELVIEW);
        glLoadMatrixd(glm::value_ptr(view));

        for (const StaticObject& o : statics) {
            if (Visible(pose, o.centre, o.radius, row_begin, row_end)) {
                glCallList(o.list);
                ++stats.objects_drawn;
            } else {
                ++stats.objects_culled;
            }
        }

        if (state.has_ball) {
            const Vec3d c{state.ball.position[0], state.ball.position[1], state.ball.position[2]};
            if (Visible(pose, c, scene.ball_radius, row_begin, row_end)) {
                glPushMatrix();
                glTranslated(c.x, c.y, c.z);
                glScaled(scene.ball_radius, scene.ball_radius, scene.ball_radius);
                glCallList(ball_lists[state.ball.colour == BallColour::PINK ? 1 : 0]);
                glPopMatrix();
                ++stats.objects_drawn;
                stats.ball_drawn = true;
                last_ball_drawn = true;
            } else {
                ++stats.objects_culled;
            }
        }

        if (figures.size() > state.robots.size()) figures.resize(state.robots.size());
        robot_vertices.clear();
        for (std::size_t i = 0; i < state.robots.size(); ++i) {
            const PosedRobot& figure = Posed(i, state.robots[i], static_cast<int>(i) == own_robot);
            if (!InBand(pose, figure, row_begin, row_end)) {
                ++stats.objects_culled;
                continue;
            }
            robot_vertices.insert(robot_vertices.end(), figure.vertices.begin(),
                                  figure.vertices.end());
            last_robots_drawn[i] = true;
            ++stats.objects_drawn;
            ++stats.robots_drawn;
        }
        DrawVertices(robot_vertices);
        // No glFinish: glReadPixels waits for the drawing it reads.
    }

    void ReadRows(int row_begin, int row_end, RgbImage& out) {
        const int rows = row_end - row_begin;
        readback.resize(static_cast<std::size_t>(k.width) * rows * 4);
        // RGBA is the framebuffer's own format: Mesa copies it as it is.
        glReadPixels(0, buffer_height - rows, k.width, rows, GL_RGBA, GL_UNSIGNED_BYTE,
                     readback.data());
        for (int i = 0; i < rows; ++i) {
            // readback's row 0 is the band's bottom row.
            RgbaToRgb(readback.data() + static_cast<std::size_t>(i) * k.width * 4,
                      out.Row(row_end - 1 - i), k.width);
        }
    }
};

Renderer::Renderer(const FieldScene& scene, int width, int height, const RenderOptions& options)
    : m_impl(new Impl) {
    if (width <= 0 || height <= 0) throw std::runtime_error("renderer size must be positive");
    // One llvmpipe thread unless the user chose otherwise: the emulator runs
    // one renderer per robot, and its frames are small.
    setenv("LP_NUM_THREADS", "0", 0);
    Impl& m = *m_impl;
    m.scene = scene;
    m.options = options;
    m.k = Ers210Intrinsics(width, height);
    m.buffer.resize(static_cast<std::size_t>(width) * height * 4);
    m.NewContext();
    m.driver = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
    if (m.driver == nullptr) m.driver = "";

    const FieldScene& s = m.scene;
    for (const Box& b : s.boxes) {
        Mesh mesh(s);
        mesh.AxisBox(b, s.materials[b.material].colour);
        m.statics.push_back(Bounded(mesh.vertices));
    }
    for (const Cylinder& c : s.cylinders) {
        Mesh mesh(s);
        mesh.UprightCylinder(c, s.materials[c.material].colour);
        m.statics.push_back(Bounded(mesh.vertices));
    }
    for (const Ring& r : s.rings) {
        Mesh mesh(s);
        mesh.FlatRing(r, s.materials[r.material].colour);
        m.statics.push_back(Bounded(mesh.vertices));
    }
    const char* balls[2] = {BALL_ORANGE, BALL_PINK};
    for (int i = 0; i < 2; ++i) {
        Mesh mesh(s);
        mesh.UnitSphere(s.materials[s.FindMaterial(balls[i])].colour);
        m.ball_lists[i] = CompileList(mesh.vertices);
    }
}

Renderer::~Renderer() {
    // The framebuffer objects and lists go with it.
    OSMesaDestroyContext(m_impl->context);
}

void Renderer::Render(const CameraPose& pose, const WorldState& state, RgbImage& out,
                      int own_robot) {
    RenderRows(pose, state, 0, m_impl->k.height, out, own_robot);
}

void Renderer::RenderRows(const CameraPose& pose, const WorldState& state, int row_begin,
                          int row_end, RgbImage& out, int own_robot) {
    Impl& m = *m_impl;
    if (out.width != m.k.width || out.height != m.k.height) out = RgbImage(m.k.width, m.k.height);
    row_begin = std::clamp(row_begin, 0, m.k.height);
    row_end = std::clamp(row_end, 0, m.k.height);
    if (row_end <= row_begin) {
        m.stats = RenderStats();
        return;
    }
    if (m.ReusesLast(pose, state, row_begin, row_end, own_robot)) {
        // The colour buffer holds this very band: only the read-back is
        // needed, and it gives the same pixels a new draw would.
        m.MakeCurrent(m.buffer_height);
        m.stats.reused = true;
    } else {
        m.Draw(pose, state, row_begin, row_end, own_robot);
        m.Remember(pose, state, row_begin, row_end, own_robot);
    }
    m.ReadRows(row_begin, row_end, out);
}

const RenderStats& Renderer::LastStats() const { return m_impl->stats; }
const Intrinsics& Renderer::GetIntrinsics() const { return m_impl->k; }
const FieldScene& Renderer::Scene() const { return m_impl->scene; }
const char* Renderer::DriverName() const { return m_impl->driver; }

}  // namespace camera
