// The virtual ERS-210's system object OVirtualRobotComm, as far as it goes
// today: the effector that plays command vectors.
//
// Programs connect their subjects to OVirtualRobotComm.Effector.OCommandVectorData.O
// (several subjects may). Each vector plays in 8 ms motion frames: a Joint2
// element one frame per value, a Joint3 element (the ears) one value per
// 128 ms, an LED2 element one value for `period` frames. The effector asserts
// ready to a subject once at start and then each time one of its vectors
// has been played (Level2 Reference §3.1: READY "after the output of the
// received OCommandVectorData is completed"); a subject that sends two at
// once (Sony's samples prime two regions) keeps one waiting behind the one
// playing, and with two in hand the effector asks for no more until one is
// left (MoNet primes two at every change of motion from a pool of four
// regions). Sony's MovingHead relies on this: after its first, single vector
// it primes two regions and has only two. Joint targets
// are clipped to the software limits (one warning per joint). Commands the
// effector cannot play (unknown primitive, wrong data type, more than 16
// frames, a null or malformed vector) are skipped with one log line each, and
// the run goes on.
//
// Every frame the servos (body/joints.h) move towards their targets, before
// the frame's new values are set. OVirtualRobotComm.Sensor.OSensorFrameVectorData.S
// notifies every 32 ms with the 31 ERS-210 sensors in the Model
// Information's order, four 8 ms frames each, numbered on the motion-frame
// counter (body/sensors.h says what they read). Not here yet: sound, power,
// the camera, the body's own motion.
#pragma once

#include <OPENR/ODataFormats.h>
#include <OPENR/OObserver.h>
#include <OPENR/OSubject.h>

#include <deque>
#include <functional>
#include <map>
#include <memory>
#include <set>
#include <string>
#include <vector>

#include "aperios/kernel.h"
#include "body/ers210_primitives.h"

namespace openr {
namespace body {

class ImageSensor;
class ImageSource;

constexpr aperios::Micros MOTION_FRAME_US = 8000;
// Joint3 outputs (the ears) are slow: one value per 16 motion frames.
constexpr int EAR_FRAMES_PER_VALUE = 16;

// One output the effector set, for traces and tests.
struct EffectorEvent {
    enum Kind { JOINT, EAR, LED };
    aperios::Micros at;
    OPrimitiveID primitive;
    Kind kind;
    slongword value;  // µrad, ojoint3_STATE*, or oledON/oledOFF
};

// The CSV of --trace outputs=FILE: a header, then one line per event.
extern const char* const EFFECTOR_CSV_HEADER;
std::string EffectorCsvLine(const EffectorEvent& event);

// The CSV of --trace joints=FILE: every 8 ms, each commanded joint's
// command and measured angle.
extern const char* const JOINTS_CSV_HEADER;
// The CSV of --trace body=FILE: every 8 ms, the body's pose and stance, and
// the camera's height above the floor.
extern const char* const BODY_CSV_HEADER;
using JointSink = std::function<void(const std::string& csv_line)>;

class VirtualRobot {
public:
    explicit VirtualRobot(aperios::Kernel& kernel);
    ~VirtualRobot();
    VirtualRobot(const VirtualRobot&) = delete;
    VirtualRobot& operator=(const VirtualRobot&) = delete;

    // Adds OVirtualRobotComm to the kernel and registers its services; the
    // runner then gives it the lifecycle hooks like any object.
    OID Install();

    // What the outputs are set to now; nullopt for one never commanded.
    std::optional<slongword> Output(OPrimitiveID primitive) const;
    void SetEventSink(std::function<void(const EffectorEvent&)> sink) { m_sink = std::move(sink); }
    void SetJointSink(JointSink sink) { m_joint_sink = std::move(sink); }
    void SetBodySink(JointSink sink) { m_body_sink = std::move(sink); }
    // Where notices for the user go (one line each, no newline): the body
    // falling over. Without a sink they go to stderr.
    void SetNoticeSink(JointSink sink) { m_notice_sink = std::move(sink); }
    // Called every 8 ms motion frame, after the body has moved and before the sensors and
    // the camera sample it: the world server's link sends the frame's move there and waits
    // for the world's answer, so one world tick passes per motion frame.
    void SetFrameHook(std::function<void(longword frame)> hook) { m_frame_hook = std::move(hook); }
    // Called every 32 ms with the sensor vector about to go to the observers (null when
    // none observes): --record copies it, --replay writes the logged one over it.
    using SensorHook = std::function<void(aperios::Micros now, OSensorFrameVectorData* vector,
                                          std::size_t size)>;
    void SetSensorHook(SensorHook hook) { m_sensor_hook = std::move(hook); }
    // Presses the pause switch at virtual time at (after Install).
    void SchedulePause(aperios::Micros at);
    // What OVirtualRobotComm.FbkImageSensor's images are made of (the camera
    // pipeline); without one the camera sends nothing.
    void SetImageSource(std::unique_ptr<ImageSource> source);

private:
    struct Playing {
        RCRegion* region;
        std::vector<int> elements;  // the elements Check found playable
        int frames;                 // how long the vector plays, in motion frames
        int played;
    };
    struct Channel {
        SubjectID subject;
        std::deque<Playing> vectors;
        bool asked = false;  // asserted ready, no notify since
        bool fed = false;    // has had a vector to play
    };

    static void OnHook(void* msg);
    static void OnStart(void* msg);
    static void OnStop(void* msg);
    static void OnConnect(void* msg);
    static void OnNotify(void* msg);
    static void OnFrame(void* msg);
    static void OnSensorControl(void* msg);
    static void OnSensorReady(void* msg);
    static void OnPause(void* msg);
    static void OnImageControl(void* msg);
    static void OnImageReady(void* msg);

    void Start();
    void Stop();
    void Receive(const ONotifyEvent& event);
    void Tick();
    void Ask(Channel& channel);
    Channel& ChannelFor(const SubjectID& subject);
    // How many frames the vector plays, after checking it (0 if it is
    // unusable), and which of its elements can be played.
    int Check(OCommandVectorData* vector, std::size_t size, std::vector<int>* elements);
    void PlayFrame(OCommandVectorData* vector, const std::vector<int>& elements, int frame);
    void Set(OPrimitiveID id, EffectorEvent::Kind kind, slongword value);
    void Complain(const std::string& what);
    void SampleSensors();
    void SendSensors(longword first_frame);

    aperios::Kernel& m_kernel;
    OID m_oid;
    std::unique_ptr<OObserver> m_effector;
    std::vector<Channel> m_channels;
    longword m_frame_event = 0;
    PrimitiveTable m_table;
    std::map<OPrimitiveID, slongword> m_outputs;
    std::set<std::string> m_complained;
    std::set<OPrimitiveID> m_clipped;
    std::function<void(const EffectorEvent&)> m_sink;
    JointSink m_joint_sink;
    JointSink m_body_sink;
    JointSink m_notice_sink;
    std::function<void(longword frame)> m_frame_hook;
    SensorHook m_sensor_hook;
    int m_falls_told = 0;
    void TraceJoints();
    void TraceBody();

    // Sensor frames: which table entry each of the 31 elements is, the four
    // frames gathered since the last notify, and the regions they go in.
    std::unique_ptr<OSubject> m_sensor;
    std::vector<int> m_sensor_entries;
    std::vector<OSensorValue> m_staging;  // [element * 4 + frame]
    std::vector<RCRegion*> m_sensor_regions;
    longword m_frame = 0;     // the 8 ms counter, 1 .. oframeMAX_NUMBER
    unsigned m_in_batch = 0;  // frames gathered for the next notify

    std::unique_ptr<ImageSensor> m_camera;
};

// Frames per sensor notify: 4 of 8 ms, every 32 ms.
constexpr unsigned SENSOR_FRAMES_PER_VECTOR = 4;

}  // namespace body
}  // namespace openr
