// The state's lookups and its fingerprint.
#include "world/state.h"

#include <cstring>

namespace world {
namespace {

// FNV-1a, 64 bit, fed field by field so padding bytes never enter the hash.
class Fnv1a {
public:
    void Bytes(const void* data, std::size_t size) {
        const auto* bytes = static_cast<const unsigned char*>(data);
        for (std::size_t i = 0; i < size; ++i) {
            m_hash ^= bytes[i];
            m_hash *= 0x100000001B3ull;
        }
    }
    template <class T>
    void Value(T value) {
        unsigned char bytes[sizeof(T)];
        std::memcpy(bytes, &value, sizeof(T));
        Bytes(bytes, sizeof(T));
    }
    std::uint64_t Get() const { return m_hash; }

private:
    std::uint64_t m_hash = 0xCBF29CE484222325ull;
};

}  // namespace

Robot* FindRobot(WorldState& state, int id) {
    for (Robot& robot : state.robots) {
        if (robot.id == id) return &robot;
    }
    return nullptr;
}

const Robot* FindRobot(const WorldState& state, int id) {
    return FindRobot(const_cast<WorldState&>(state), id);
}

std::uint64_t HashWorldState(const WorldState& state) {
    Fnv1a h;
    h.Value(state.tick);
    h.Value(state.ball.x);
    h.Value(state.ball.y);
    h.Value(state.ball.vx);
    h.Value(state.ball.vy);
    h.Value(state.score[0]);
    h.Value(state.score[1]);
    h.Value(state.last_touch_id);
    h.Value(static_cast<std::uint64_t>(state.robots.size()));
    for (const Robot& r : state.robots) {
        h.Value(r.id);
        h.Value(static_cast<std::uint64_t>(r.name.size()));
        h.Bytes(r.name.data(), r.name.size());
        h.Value(static_cast<std::uint8_t>(r.team));
        h.Value(r.x);
        h.Value(r.y);
        h.Value(r.heading);
        h.Value(r.length);
        h.Value(r.width);
        h.Value(static_cast<std::uint8_t>(r.frozen));
        h.Value(static_cast<std::uint8_t>(r.off_field));
        h.Value(static_cast<std::uint8_t>(r.touching_ball));
        h.Value(static_cast<std::uint8_t>(r.blocked));
        h.Value(r.ball_touches);
        h.Value(r.distance_walked);
        h.Value(static_cast<std::uint8_t>(r.walk_marked));
        h.Value(r.walk_mark_x);
        h.Value(r.walk_mark_y);
        h.Value(r.walked_to_mark);
    }
    return h.Get();
}

}  // namespace world
