// OVirtualRobotAudioComm: the speaker plays sound vectors in virtual time,
// the mic sends 32 ms of stereo sound every 32 ms.
#include "sound/audio_robot.h"

#include <MCOOP.h>
#include <OPENR/OPENRMessages.h>
#include <OPENR/OSyslog.h>

#include <cstddef>
#include <cstring>

#include "body/ers210_primitives.h"

namespace openr {
namespace sound {

namespace {

// The kernel calls entries as plain functions; one audio robot per process.
VirtualAudio* g_audio = nullptr;

const char* const SPEAKER_SERVICE = "OVirtualRobotAudioComm.Speaker.OSoundVectorData.O";
const char* const MIC_SERVICE = "OVirtualRobotAudioComm.Mic.OSoundVectorData.S";
const char* const SPEAKER_LOCATOR = "PRM:/r1/c1/c2/c3/s1-Speaker:S1";
const char* const MIC_LOCATOR = "PRM:/r1/c1/c2/c3/m1-Mic:M1";

// OVirtualRobotAudioComm's entries after the four hooks.
const Selector SPEAKER_CONNECT = 4;
const Selector SPEAKER_NOTIFY = 5;
const Selector PLAYED = 6;
const Selector MIC_CONTROL = 7;
const Selector MIC_READY = 8;
const Selector MIC_FRAME = 9;

// The two sound types of the ERS-210's speaker (Model Information §3.2:
// ospksndMONO8K8B, the default, and ospksndMONO16K16B).
bool SpeakerPlays(const WavFormat& f) {
    return f.channels == 1 &&
           ((f.rate == 8000 && f.bits == 8) || (f.rate == 16000 && f.bits == 16));
}

std::string FormatName(OSoundFormat format) {
    switch (format) {
        case osoundformatPCM:
            return "PCM";
        case osoundformatUSB_MIDI:
            return "USB MIDI";
        case osoundformatSMF:
            return "SMF";
        default:
            return "format " + std::to_string(format);
    }
}

OPrimitiveID IdOf(const char* locator) {
    body::PrimitiveTable table = body::Ers210Primitives();
    int index = body::FindPrimitive(table, locator);
    return index < 0 ? oprimitiveID_UNDEF : body::PrimitiveIDOfIndex(static_cast<size_t>(index));
}

void ReplySuccess() {
    OStatusMessage reply(oSUCCESS);
    Reply(&reply, sizeof(reply));
}

}  // namespace

VirtualAudio::VirtualAudio(aperios::Kernel& kernel)
    : m_kernel(kernel), m_speaker_id(IdOf(SPEAKER_LOCATOR)), m_mic_id(IdOf(MIC_LOCATOR)),
      m_speaker(new OObserver), m_mic(new OSubject) {}

VirtualAudio::~VirtualAudio() {
    for (Sound& s : m_queue) s.region->RemoveReference();
    m_mic.reset();
    for (RCRegion* r : m_mic_regions) r->RemoveReference();
    if (g_audio == this) g_audio = nullptr;
}

OID VirtualAudio::Install() {
    g_audio = this;
    m_oid = m_kernel.AddObject("OVirtualRobotAudioComm", aperios::SYSTEM_OBJECT_FILE);
    m_kernel.SetEntry(m_oid, oentryINIT, OnHook, "Init");
    m_kernel.SetEntry(m_oid, oentrySTART, OnStart, "Start");
    m_kernel.SetEntry(m_oid, oentrySTOP, OnStop, "Stop");
    m_kernel.SetEntry(m_oid, oentryDESTROY, OnHook, "Destroy");
    m_kernel.SetEntry(m_oid, SPEAKER_CONNECT, OnConnect, "Speaker.Connect");
    m_kernel.SetEntry(m_oid, SPEAKER_NOTIFY, OnNotify, "Speaker.Notify");
    m_kernel.SetEntry(m_oid, PLAYED, OnPlayed, "Speaker.Played");
    m_speaker->SetNotifyEntry(OServiceEntry(m_oid, SPEAKER_NOTIFY));
    // Sony's SoundPlay primes two vectors and notifies once; take every unit.
    m_speaker->SetBufCtrlParam(0, 1, MAX_NUM_DATA);
    m_kernel.RegisterService(SPEAKER_SERVICE, OServiceEntry(m_oid, SPEAKER_CONNECT));
    m_kernel.SetEntry(m_oid, MIC_CONTROL, OnMicControl, "Mic.Control");
    m_kernel.SetEntry(m_oid, MIC_READY, OnMicReady, "Mic.Ready");
    m_kernel.SetEntry(m_oid, MIC_FRAME, OnMicFrame, "Mic.Frame");
    m_mic->SetReadyEntry(OServiceEntry(m_oid, MIC_READY));
    m_kernel.RegisterService(MIC_SERVICE, OServiceEntry(m_oid, MIC_CONTROL));
    return m_oid;
}

bool VirtualAudio::SetSpeakerWav(const std::string& path, std::string* error) {
    // The ERS-210's default sound type until the first sound says otherwise.
    if (!m_wav.Open(path, WavFormat{1, 8000, 8})) {
        *error = path + ": cannot write the speaker's WAV file";
        return false;
    }
    m_wav_path = path;
    return true;
}

bool VirtualAudio::ReadMicWav(const std::string& path, std::vector<std::uint8_t>* stereo,
                              std::string* error) {
    WavData wav;
    if (!ReadWav(path, &wav, error)) return false;
    const WavFormat& f = wav.format;
    if (f.rate != MIC_RATE || f.bits != MIC_BITS || (f.channels != 1 && f.channels != 2)) {
        *error = path + ": the mic hears 16000 Hz 16-bit PCM, mono or stereo; this file is " +
                 FormatText(f);
        return false;
    }
    if (f.channels == 2) {
        *stereo = std::move(wav.samples);
        return true;
    }
    stereo->clear();
    stereo->reserve(wav.samples.size() * 2);
    for (std::size_t i = 0; i + 1 < wav.samples.size(); i += 2) {
        for (int side = 0; side < 2; ++side) {
            stereo->push_back(wav.samples[i]);
            stereo->push_back(wav.samples[i + 1]);
        }
    }
    return true;
}

void VirtualAudio::OnHook(void*) { ReplySuccess(); }

void VirtualAudio::OnStart(void*) {
    g_audio->Start();
    ReplySuccess();
}

void VirtualAudio::OnStop(void*) {
    g_audio->Stop();
    ReplySuccess();
}

// The speaker is ready as soon as a subject connects: on the robot it runs
// before any program starts, so its first ready reaches a program before its
// DoStart (Sony's SoundPlay relies on this: it ignores a ready before its
// DoStart, and one after it would find both its buffers still out).
void VirtualAudio::OnConnect(void* msg) {
    g_audio->m_speaker->ConnectHandler(*static_cast<OConnectMessage*>(msg));
    for (SubjectConstIterator it = g_audio->m_speaker->begin(); it != g_audio->m_speaker->end();
         ++it) {
        std::size_t channel = g_audio->ChannelFor(*it);
        // Each subject once: another subject's connection is no news to this one.
        if (!g_audio->m_channels[channel].asked) g_audio->Ask(channel);
    }
}

void VirtualAudio::OnNotify(void* msg) {
    ONotifyEvent event;
    g_audio->m_speaker->NotifyHandler(*static_cast<ONotifyMessage*>(msg), &event);
    g_audio->Receive(event);
}

void VirtualAudio::OnPlayed(void*) { g_audio->Played(); }

void VirtualAudio::OnMicControl(void* msg) {
    g_audio->m_mic->ControlHandler(*static_cast<OControlMessage*>(msg));
}

void VirtualAudio::OnMicReady(void* msg) {
    g_audio->m_mic->ReadyHandler(*static_cast<OReadyMessage*>(msg));
}

void VirtualAudio::OnMicFrame(void*) { g_audio->Hear(); }

// Connections are made before Start: with no one at the mic, no frames, so
// runs without sound keep their message traces as they were.
void VirtualAudio::Start() {
    if (m_mic->NumberOfObservers() == 0) return;
    m_mic_event = m_kernel.SetTimeEvent(MIC_PERIOD_US, MIC_PERIOD_US, m_oid, MIC_FRAME, nullptr, 0);
}

void VirtualAudio::Stop() {
    if (m_mic_event != 0) m_kernel.CancelEvent(m_mic_event);
    m_mic_event = 0;
}

std::size_t VirtualAudio::ChannelFor(const SubjectID& subject) {
    for (std::size_t i = 0; i < m_channels.size(); ++i) {
        if (m_channels[i].subject == subject) return i;
    }
    m_channels.push_back(Channel{subject, false});
    return m_channels.size() - 1;
}

// Every call asserts ready: the robot answers each buffer that has played, whether or not
// the subject answered the ready before.
void VirtualAudio::Ask(std::size_t channel) {
    Channel& c = m_channels[channel];
    c.asked = true;
    m_speaker->AssertReady(c.subject);
}

// One line per distinct complaint, naming the object that sent the sound.
void VirtualAudio::Complain(const std::string& what) {
    const std::string line = m_from.empty() ? what : what + " from " + m_from;
    if (m_complained.insert(line).second) {
        osyslog(osyslogWARNING, "OVirtualRobotAudioComm: %s", line.c_str());
    }
}

aperios::Micros VirtualAudio::Check(OSoundVectorData* vector, std::size_t size,
                                    std::vector<int>* elements) {
    if (vector == nullptr || size < sizeof(ODataVectorInfo)) {
        Complain("ignored a notify without a sound vector");
        return 0;
    }
    const ODataVectorInfo& v = vector->vectorInfo;
    if (v.type != odataSOUND_VECTOR) {
        Complain("ignored data of type " + std::to_string(v.type) + ", not a sound vector");
        return 0;
    }
    const std::size_t infos = offsetof(OSoundVectorData, info);
    if (v.numData > v.maxNumData || infos + v.numData * sizeof(OSoundInfo) > size) {
        Complain("ignored a sound vector whose numData does not fit it");
        return 0;
    }
    aperios::Micros duration = 0;
    for (longword i = 0; i < v.numData; ++i) {
        const OSoundInfo* info = vector->GetInfo(static_cast<int>(i));
        // The manual says odataSOUND; Sony's SoundPlay sets odataSOUND_VECTOR.
        if (info->type != odataSOUND && info->type != odataSOUND_VECTOR) {
            Complain("ignored a sound element of data type " + std::to_string(info->type));
            continue;
        }
        if (info->primitiveID != m_speaker_id) {
            Complain("ignored a sound element for primitive ID " +
                     std::to_string(info->primitiveID) + ", not the speaker");
            continue;
        }
        const WavFormat f{info->channel, info->samplingRate, info->bitsPerSample};
        if (info->format != osoundformatPCM || !SpeakerPlays(f)) {
            Complain("ignored a sound element of " + FormatName(info->format) + " " +
                     FormatText(f) +
                     " (the ERS-210 speaker plays PCM mono 8000 Hz 8-bit or 16000 Hz 16-bit)");
            continue;
        }
        if (info->dataSize > info->maxDataSize ||
            static_cast<std::size_t>(info->dataOffset) + info->dataSize > size) {
            Complain("ignored a sound element whose dataSize runs past its buffer");
            continue;
        }
        if (info->dataSize == 0) continue;
        elements->push_back(static_cast<int>(i));
        duration += static_cast<aperios::Micros>(info->dataSize / f.BytesPerFrame()) * 1000000 /
                    static_cast<aperios::Micros>(f.rate);
    }
    return duration;
}

void VirtualAudio::Receive(const ONotifyEvent& event) {
    std::size_t channel = ChannelFor(event.SenderID());
    const aperios::ObjectInfo* sender = m_kernel.Object(event.SenderID().oid);
    m_from = sender ? sender->name : "?";
    bool kept = false;
    for (int i = 0; i < event.NumOfData(); ++i) {
        RCRegion* region = event.RCData(i);
        auto* vector = region ? reinterpret_cast<OSoundVectorData*>(region->Base()) : nullptr;
        std::vector<int> elements;
        aperios::Micros duration = Check(vector, region ? region->Size() : 0, &elements);
        if (duration <= 0) continue;
        // Our own reference: the region stays with us until it has played.
        region->AddReference();
        m_queue.push_back(Sound{channel, region, std::move(elements), duration});
        kept = true;
    }
    m_from.clear();
    // Nothing to play (every vector was refused): ask again, so the run goes on.
    if (!kept) Ask(channel);
    if (!m_playing) PlayNext();
}

void VirtualAudio::PlayNext() {
    if (m_queue.empty()) return;
    m_playing = true;
    Sound& s = m_queue.front();
    auto* vector = reinterpret_cast<OSoundVectorData*>(s.region->Base());
    // Back to back: a sound queued behind another starts when that one ends,
    // not when its end message happened to be dispatched.
    const aperios::Micros start = m_play_end > m_kernel.Now() ? m_play_end : m_kernel.Now();
    m_play_end = start + s.duration;
    for (int i : s.elements) Record(vector, i);
    if (m_sink) {
        const OSoundInfo* info = vector->GetInfo(s.elements.front());
        std::size_t bytes = 0;
        for (int i : s.elements) bytes += vector->GetInfo(i)->dataSize;
        m_sink(SpeakerEvent{start, s.duration,
                            WavFormat{info->channel, info->samplingRate, info->bitsPerSample},
                            bytes});
    }
    m_kernel.SetTimeEvent(m_play_end - m_kernel.Now(), 0, m_oid, PLAYED, nullptr, 0);
}

void VirtualAudio::Played() {
    if (m_queue.empty()) return;
    Sound s = m_queue.front();
    m_queue.pop_front();
    m_playing = false;
    s.region->RemoveReference();
    Ask(s.channel);
    PlayNext();
}

void VirtualAudio::Record(OSoundVectorData* vector, int element) {
    if (!m_wav.IsOpen()) return;
    const OSoundInfo* info = vector->GetInfo(element);
    const WavFormat f{info->channel, info->samplingRate, info->bitsPerSample};
    if (!m_wav_started && f != m_wav.Format()) {
        if (!m_wav.Open(m_wav_path, f)) {
            Complain(m_wav_path + ": cannot write the speaker's WAV file");
            m_wav.Close();
            return;
        }
    }
    if (f != m_wav.Format()) {
        Complain("played " + FormatText(f) + " sound, left out of " + m_wav_path + " which is " +
                 FormatText(m_wav.Format()));
        return;
    }
    m_wav_started = true;
    const std::uint8_t* data = vector->GetData(element);
    if (f.bits == 8) {
        std::vector<std::uint8_t> flipped(data, data + info->dataSize);
        for (std::uint8_t& b : flipped) b ^= 0x80;
        m_wav.Append(flipped.data(), flipped.size());
    } else {
        m_wav.Append(data, info->dataSize);
    }
}

void VirtualAudio::Hear() {
    const std::size_t at = m_mic_at;
    m_mic_at += MIC_BYTES_PER_VECTOR;
    const longword first_frame = m_mic_frame;
    m_mic_frame = m_mic_frame + MIC_FRAMES_PER_VECTOR > oframeMAX_NUMBER
                      ? m_mic_frame + MIC_FRAMES_PER_VECTOR - oframeMAX_NUMBER
                      : m_mic_frame + MIC_FRAMES_PER_VECTOR;
    if (m_mic->NumberOfObservers() == 0) return;
    const std::size_t info_offset = offsetof(OSoundVectorData, info);
    const std::size_t data_offset = info_offset + sizeof(OSoundInfo);
    const std::size_t total = data_offset + MIC_BYTES_PER_VECTOR;
    RCRegion* region = nullptr;
    for (RCRegion* r : m_mic_regions) {
        if (r->NumberOfReference() == 1) {
            region = r;
            break;
        }
    }
    if (region == nullptr) {
        region = new RCRegion(total);
        m_mic_regions.push_back(region);
    }
    auto* vector = reinterpret_cast<OSoundVectorData*>(region->Base());
    std::memset(vector, 0, total);
    ODataVectorInfo& v = vector->vectorInfo;
    v.totalSize = static_cast<longword>(total);
    v.type = odataSOUND_VECTOR;
    v.infoOffset = static_cast<longword>(info_offset);
    v.infoSize = sizeof(OSoundInfo);
    v.maxNumData = 1;
    v.numData = 1;
    v.syncKey = ovrsynckeyUNDEF;
    OSoundInfo* info = vector->GetInfo(0);
    info->type = odataSOUND;
    info->primitiveID = m_mic_id;
    info->frameNumber = first_frame;
    info->frameSize = static_cast<longword>(MIC_BYTES_PER_VECTOR / MIC_FRAMES_PER_VECTOR);
    info->dataOffset = static_cast<longword>(data_offset);
    info->maxDataSize = static_cast<longword>(MIC_BYTES_PER_VECTOR);
    info->dataSize = static_cast<longword>(MIC_BYTES_PER_VECTOR);
    info->format = osoundformatPCM;
    info->channel = osoundchannelSTEREO;
    info->samplingRate = MIC_RATE;
    info->bitsPerSample = MIC_BITS;
    info->actualDataSize = static_cast<longword>(MIC_BYTES_PER_VECTOR);
    std::uint8_t* data = vector->GetData(0);
    if (at < m_mic_samples.size()) {
        const std::size_t n = m_mic_samples.size() - at < MIC_BYTES_PER_VECTOR
                                  ? m_mic_samples.size() - at
                                  : MIC_BYTES_PER_VECTOR;
        std::memcpy(data, m_mic_samples.data() + at, n);  // the rest stays silent
    }
    m_mic->SetData(region);
    m_mic->NotifyObservers();
}

}  // namespace sound
}  // namespace openr
