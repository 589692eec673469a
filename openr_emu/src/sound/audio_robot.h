// The virtual ERS-210's system object OVirtualRobotAudioComm: the speaker
// and the microphone (Level2 Reference §3.2, Model Information §3.2, §4.1.5).
//
// OVirtualRobotAudioComm.Speaker.OSoundVectorData.O plays sound vectors in
// the order they arrive, each in its own length of virtual time: dataSize /
// (samplingRate * bitsPerSample / 8 * channels) seconds, one after the other
// without gaps. The speaker asserts ready to a subject once when it connects
// (so that it arrives before the program's DoStart, as on the robot) and then
// each time one of its vectors has finished playing (Level2 §3.2: "After the
// output of the received data is finished, a READY EVENT is sent"), whether
// or not the subject answered the ready before, so a
// subject that primes two regions, as Sony's SoundPlay does, keeps one
// waiting behind the one playing. The ERS-210's speaker plays linear PCM
// mono at 8000 Hz 8-bit (signed samples) or 16000 Hz 16-bit; a sound element
// of another format, a wrong primitive or a size past its buffer is skipped
// with one log line, and the run goes on.
//
// What plays can be written to a WAV file (SetSpeakerWav): the samples as
// played, at their own rate and width, nothing resampled. The file takes the
// format of the first element played; 8-bit samples are stored offset binary,
// as WAVE requires, which is the speaker's signed byte with its top bit
// flipped. An element of another format than the file's still plays, in
// time, but is left out of the file (one log line).
//
// OVirtualRobotAudioComm.Mic.OSoundVectorData.S notifies every 32 ms with one
// sound element of 512 stereo samples, 16000 Hz 16-bit (2048 bytes): silence,
// or the samples of a WAV file given with SetMicWav (16000 Hz 16-bit PCM;
// mono is heard on both channels). After the file's end the mic hears
// silence. The mic hears from the start, 32 ms after the objects' DoStart;
// a tree that connects no observer to it gets no mic frames at all.
#pragma once

#include <OPENR/ODataFormats.h>
#include <OPENR/OObserver.h>
#include <OPENR/OSubject.h>

#include <deque>
#include <functional>
#include <memory>
#include <set>
#include <string>
#include <vector>

#include "aperios/kernel.h"
#include "sound/wav.h"

namespace openr {
namespace sound {

constexpr aperios::Micros MIC_PERIOD_US = 32000;
constexpr std::uint32_t MIC_RATE = 16000;
constexpr std::uint16_t MIC_CHANNELS = 2;
constexpr std::uint16_t MIC_BITS = 16;
constexpr std::size_t MIC_SAMPLES_PER_VECTOR = 512;  // per channel: 32 ms at 16 kHz
constexpr std::size_t MIC_BYTES_PER_VECTOR = MIC_SAMPLES_PER_VECTOR * MIC_CHANNELS * MIC_BITS / 8;
// Mic vectors are numbered on 8 ms frames, as sensor frames are: four each.
constexpr longword MIC_FRAMES_PER_VECTOR = 4;

// One sound element the speaker started to play, for traces and tests.
struct SpeakerEvent {
    aperios::Micros at;        // when it starts to sound
    aperios::Micros duration;  // how long it sounds
    WavFormat format;
    std::size_t bytes;
};

class VirtualAudio {
public:
    explicit VirtualAudio(aperios::Kernel& kernel);
    ~VirtualAudio();
    VirtualAudio(const VirtualAudio&) = delete;
    VirtualAudio& operator=(const VirtualAudio&) = delete;

    // Adds OVirtualRobotAudioComm to the kernel and registers its two
    // services; the runner then gives it the lifecycle hooks like any object.
    OID Install();

    // Writes what the speaker plays to path (created now, empty until the
    // first sound); false with *error naming the file when it cannot.
    bool SetSpeakerWav(const std::string& path, std::string* error);
    // Reads what the mic is to hear from path, as the mic sends it (stereo
    // 16-bit); false with *error ("FILE: ...") when the file cannot be read
    // or is not 16000 Hz 16-bit PCM, mono or stereo.
    static bool ReadMicWav(const std::string& path, std::vector<std::uint8_t>* stereo,
                           std::string* error);
    // The mic hears these samples (stereo 16-bit) from the start.
    void SetMicSamples(std::vector<std::uint8_t> stereo) { m_mic_samples = std::move(stereo); }
    void SetSpeakerSink(std::function<void(const SpeakerEvent&)> sink) { m_sink = std::move(sink); }
    // Closes the speaker's WAV file (it is whole at any moment anyway).
    void Finish() { m_wav.Close(); }

private:
    struct Sound {
        std::size_t channel;        // index in m_channels
        RCRegion* region;           // our reference, dropped once it has played
        std::vector<int> elements;  // the elements Check found playable
        aperios::Micros duration;
    };
    struct Channel {
        SubjectID subject;
        bool asked = false;  // asserted ready at least once (at connect)
    };

    static void OnHook(void* msg);
    static void OnStart(void* msg);
    static void OnStop(void* msg);
    static void OnConnect(void* msg);
    static void OnNotify(void* msg);
    static void OnPlayed(void* msg);
    static void OnMicControl(void* msg);
    static void OnMicReady(void* msg);
    static void OnMicFrame(void* msg);

    void Start();
    void Stop();
    void Receive(const ONotifyEvent& event);
    aperios::Micros Check(OSoundVectorData* vector, std::size_t size, std::vector<int>* elements);
    void PlayNext();
    void Played();
    void Record(OSoundVectorData* vector, int element);
    void Ask(std::size_t channel);
    std::size_t ChannelFor(const SubjectID& subject);
    void Complain(const std::string& what);
    void Hear();

    aperios::Kernel& m_kernel;
    OID m_oid;
    OPrimitiveID m_speaker_id;
    OPrimitiveID m_mic_id;
    std::set<std::string> m_complained;
    std::string m_from;  // the object whose notify is being checked

    std::unique_ptr<OObserver> m_speaker;
    std::vector<Channel> m_channels;
    std::deque<Sound> m_queue;  // the front is playing once m_playing is set
    bool m_playing = false;
    aperios::Micros m_play_end = 0;  // when the sound playing now ends
    std::string m_wav_path;
    WavWriter m_wav;
    bool m_wav_started = false;  // the file holds sound, its format is fixed
    std::function<void(const SpeakerEvent&)> m_sink;

    std::unique_ptr<OSubject> m_mic;
    std::vector<RCRegion*> m_mic_regions;
    std::vector<std::uint8_t> m_mic_samples;  // stereo 16-bit, as sent
    std::size_t m_mic_at = 0;                 // bytes heard so far
    longword m_mic_frame = 1;                 // the next vector's first 8 ms frame
    longword m_mic_event = 0;
};

}  // namespace sound
}  // namespace openr
