// The touch sensors pressed from outside the robot: a scenario or a command
// line (aibo-robot --press NAME@T+D) presses the head, chin or back sensor
// at a virtual time for a while, and the sensors read pressed meanwhile.
//
// Names and what a press reads (Model Information §4.1.1 and §4.1.6):
//   head        PRM:/r1/c1/c2/c3/f1-Sensor:f1 (head sensor, back part), and
//   head-front  PRM:/r1/c1/c2/c3/f2-Sensor:f2: pressure sensors, 0 to
//               980665 µN (100 gf); a press reads the full 100 gf.
//   chin        PRM:/r1/c1/c2/c3/c4/s5-Sensor:s5, a switch: 1.
//   back        PRM:/r6/s1-Sensor:s1, a switch: 1.
#pragma once

#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include <OPENR/ODataFormats.h>

namespace openr {
namespace body {

// What a pressed head sensor reads, µN: its full scale.
const slongword HEAD_PRESSED_UN = 980665;

struct Press {
    std::string name;   // head, head-front, chin or back
    double at_s = 0.0;  // virtual seconds from the start
    double for_s = 0.0;
};

// Parses NAME@T+D (T and D in seconds, D > 0). On bad text returns nothing
// and sets error to a sentence naming what is wrong.
std::optional<Press> ParsePress(const std::string& text, std::string* error);

// The locator a press name presses, or nullptr.
const char* LocatorOfPress(const std::string& name);

class Touch {
public:
    void Schedule(const Press& press);
    // The virtual time the readings are for; the virtual robot sets it each frame.
    void SetTime(double seconds);
    // What the sensor at locator reads for the presses now, or nothing when
    // no press holds it.
    std::optional<slongword> Reading(const char* locator) const;

private:
    mutable std::mutex m_mutex;
    std::vector<Press> m_presses;
    double m_now_s = 0.0;
};

Touch& ProcessTouch();

}  // namespace body
}  // namespace openr
