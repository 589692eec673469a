// Scheduled presses of the touch sensors.
#include "touch.h"

#include <cmath>
#include <cstdlib>
#include <cstring>

namespace openr {
namespace body {

namespace {

struct Named {
    const char* name;
    const char* locator;
    slongword pressed;
};

const Named SENSORS[] = {
    {"head", "PRM:/r1/c1/c2/c3/f1-Sensor:f1", HEAD_PRESSED_UN},
    {"head-front", "PRM:/r1/c1/c2/c3/f2-Sensor:f2", HEAD_PRESSED_UN},
    {"chin", "PRM:/r1/c1/c2/c3/c4/s5-Sensor:s5", 1},
    {"back", "PRM:/r6/s1-Sensor:s1", 1},
};

const Named* Find(const std::string& name) {
    for (const Named& n : SENSORS)
        if (name == n.name) return &n;
    return nullptr;
}

bool Seconds(const std::string& text, double* value) {
    if (text.empty()) return false;
    char* end = nullptr;
    *value = std::strtod(text.c_str(), &end);
    return *end == 0 && std::isfinite(*value) && *value >= 0.0;
}

}  // namespace

std::optional<Press> ParsePress(const std::string& text, std::string* error) {
    const size_t at = text.find('@');
    const size_t plus = text.find('+', at == std::string::npos ? 0 : at);
    if (at == std::string::npos || plus == std::string::npos) {
        *error = "expected NAME@T+D (seconds), e.g. head@1.0+0.5: " + text;
        return std::nullopt;
    }
    Press press;
    press.name = text.substr(0, at);
    if (Find(press.name) == nullptr) {
        *error = "unknown sensor '" + press.name + "' (head, head-front, chin or back): " + text;
        return std::nullopt;
    }
    if (!Seconds(text.substr(at + 1, plus - at - 1), &press.at_s)) {
        *error = "the press time is not a number of seconds: " + text;
        return std::nullopt;
    }
    if (!Seconds(text.substr(plus + 1), &press.for_s) || press.for_s <= 0.0) {
        *error = "the press length is not a positive number of seconds: " + text;
        return std::nullopt;
    }
    return press;
}

const char* LocatorOfPress(const std::string& name) {
    const Named* n = Find(name);
    return n != nullptr ? n->locator : nullptr;
}

void Touch::Schedule(const Press& press) {
    std::lock_guard<std::mutex> lock(m_mutex);
    m_presses.push_back(press);
}

void Touch::SetTime(double seconds) {
    std::lock_guard<std::mutex> lock(m_mutex);
    m_now_s = seconds;
}

std::optional<slongword> Touch::Reading(const char* locator) const {
    std::lock_guard<std::mutex> lock(m_mutex);
    for (const Press& p : m_presses) {
        const Named* n = Find(p.name);
        if (n == nullptr || std::strcmp(n->locator, locator) != 0) continue;
        if (m_now_s >= p.at_s && m_now_s < p.at_s + p.for_s) return n->pressed;
    }
    return std::nullopt;
}

Touch& ProcessTouch() {
    static Touch touch;
    return touch;
}

}  // namespace body
}  // namespace openr
