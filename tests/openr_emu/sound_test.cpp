// Tests sound: the WAV reader and writer (round trip, the header's bytes,
// files they must refuse), the layout OPENR::NewSoundVectorData gives, the
// speaker's and mic's OPENR::ControlPrimitive requests, and
// OVirtualRobotAudioComm: the speaker plays vectors back to back in their
// own length of virtual time, asks for the next one when one has played,
// writes what it played to a WAV file and skips what it cannot play; the mic
// sends 512 stereo samples every 32 ms, from a WAV file, then silence.
#include <MCOOP.h>
#include <OPENR/OObserver.h>
#include <OPENR/OPENRAPI.h>
#include <OPENR/OSubject.h>

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <memory>
#include <vector>

#include "aperios/kernel.h"
#include "sound/audio_robot.h"
#include "sound/wav.h"

namespace {

using aperios::Kernel;
using aperios::Micros;
using openr::sound::SpeakerEvent;
using openr::sound::VirtualAudio;
using openr::sound::WavData;
using openr::sound::WavFormat;

std::filesystem::path TempPath(const std::string& name) {
    return std::filesystem::temp_directory_path() /
           ("aibo_sound_" + std::to_string(getpid()) + "_" + name);
}

std::vector<std::uint8_t> Bytes(const std::filesystem::path& path) {
    std::ifstream in(path, std::ios::binary);
    return std::vector<std::uint8_t>((std::istreambuf_iterator<char>(in)),
                                     std::istreambuf_iterator<char>());
}

void WriteBytes(const std::filesystem::path& path, const std::vector<std::uint8_t>& bytes) {
    std::ofstream out(path, std::ios::binary);
    out.write(reinterpret_cast<const char*>(bytes.data()),
              static_cast<std::streamsize>(bytes.size()));
}

// A whole WAV file in memory.
std::vector<std::uint8_t> WavFile(const WavFormat& f, const std::vector<std::uint8_t>& samples) {
    std::vector<std::uint8_t> bytes =
        openr::sound::WavHeader(f, static_cast<std::uint32_t>(samples.size()));
    bytes.insert(bytes.end(), samples.begin(), samples.end());
    return bytes;
}

// ---------------------------------------------------------------------------
// WAV files
// ---------------------------------------------------------------------------

TEST(WavTest, HeaderIsTheCanonical44Bytes) {
    std::vector<std::uint8_t> h = openr::sound::WavHeader(WavFormat{2, 16000, 16}, 2048);
    ASSERT_EQ(h.size(), 44u);
    EXPECT_EQ(std::memcmp(h.data(), "RIFF", 4), 0);
    EXPECT_EQ(h[4] | h[5] << 8 | h[6] << 16, 36 + 2048);
    EXPECT_EQ(std::memcmp(h.data() + 8, "WAVEfmt ", 8), 0);
    EXPECT_EQ(h[20], 1);                                 // PCM
    EXPECT_EQ(h[22], 2);                                 // channels
    EXPECT_EQ(h[24] | h[25] << 8, 16000);                // rate
    EXPECT_EQ(h[28] | h[29] << 8 | h[30] << 16, 64000);  // bytes per second
    EXPECT_EQ(h[32], 4);                                 // block align
    EXPECT_EQ(h[34], 16);                                // bits
    EXPECT_EQ(std::memcmp(h.data() + 36, "data", 4), 0);
    EXPECT_EQ(h[40] | h[41] << 8, 2048);
}

TEST(WavTest, WriterAndReaderRoundTrip) {
    auto path = TempPath("round.wav");
    openr::sound::WavWriter writer;
    ASSERT_TRUE(writer.Open(path.string(), WavFormat{1, 8000, 8}));
    std::vector<std::uint8_t> a = {1, 2, 3}, b = {250, 128};
    ASSERT_TRUE(writer.Append(a.data(), a.size()));
    // Whole after every append: readable before it is closed.
    WavData mid;
    std::string error;
    ASSERT_TRUE(openr::sound::ParseWav(Bytes(path), &mid, &error)) << error;
    EXPECT_EQ(mid.samples, a);
    ASSERT_TRUE(writer.Append(b.data(), b.size()));
    writer.Close();
    WavData back;
    ASSERT_TRUE(openr::sound::ReadWav(path.string(), &back, &error)) << error;
    EXPECT_EQ(back.format, (WavFormat{1, 8000, 8}));
    EXPECT_EQ(back.samples, (std::vector<std::uint8_t>{1, 2, 3, 250, 128}));
    std::filesystem::remove(path);
}

TEST(WavTest, ReaderSkipsOtherChunksAndCutsAShortDataChunk) {
    std::vector<std::uint8_t> bytes = {'R', 'I', 'F', 'F', 0, 0, 0, 0, 'W', 'A', 'V', 'E'};
    std::vector<std::uint8_t> header = openr::sound::WavHeader(WavFormat{1, 16000, 16}, 0);
    // An odd-sized LIST chunk (padded to even) before fmt.
    std::vector<std::uint8_t> list = {'L', 'I', 'S', 'T', 3, 0, 0, 0, 'a', 'b', 'c', 0};
    bytes.insert(bytes.end(), list.begin(), list.end());
    bytes.insert(bytes.end(), header.begin() + 12, header.begin() + 36);  // fmt chunk
    // A data chunk that claims 100 bytes and has 5: two whole samples remain.
    std::vector<std::uint8_t> data = {'d', 'a', 't', 'a', 100, 0, 0, 0, 1, 2, 3, 4, 5};
    bytes.insert(bytes.end(), data.begin(), data.end());
    WavData wav;
    std::string error;
    ASSERT_TRUE(openr::sound::ParseWav(bytes, &wav, &error)) << error;
    EXPECT_EQ(wav.format, (WavFormat{1, 16000, 16}));
    EXPECT_EQ(wav.samples, (std::vector<std::uint8_t>{1, 2, 3, 4}));
}

TEST(WavTest, ReaderRefusesWhatIsNotPcmWave) {
    WavData wav;
    std::string error;
    EXPECT_FALSE(
        openr::sound::ParseWav({'J', 'U', 'N', 'K', 0, 0, 0, 0, 0, 0, 0, 0}, &wav, &error));
    EXPECT_EQ(error, "not a RIFF file");
    std::vector<std::uint8_t> adpcm = WavFile(WavFormat{1, 8000, 8}, {1, 2});
    adpcm[20] = 2;
    EXPECT_FALSE(openr::sound::ParseWav(adpcm, &wav, &error));
    EXPECT_EQ(error, "format tag 2, not linear PCM (1)");
    std::vector<std::uint8_t> no_data = WavFile(WavFormat{1, 8000, 8}, {});
    no_data.resize(36);
    EXPECT_FALSE(openr::sound::ParseWav(no_data, &wav, &error));
    EXPECT_EQ(error, "no data chunk");
    EXPECT_FALSE(openr::sound::ReadWav("/nonexistent/x.wav", &wav, &error));
    EXPECT_EQ(error, "/nonexistent/x.wav: cannot open");
}

// ---------------------------------------------------------------------------
// OPENR::NewSoundVectorData
// ---------------------------------------------------------------------------

class SoundVectorTest : public ::testing::Test {
protected:
    void SetUp() override { aperios::SetActiveKernel(&kernel); }
    void TearDown() override { aperios::SetActiveKernel(nullptr); }

    Kernel kernel;
};

TEST_F(SoundVectorTest, LayoutIsHeaderThenInfosThenBuffers) {
    MemoryRegionID mem = 0;
    OSoundVectorData* vec = NULL;
    ASSERT_EQ(OPENR::NewSoundVectorData(2, 256, &mem, &vec), oSUCCESS);
    ASSERT_NE(vec, static_cast<OSoundVectorData*>(NULL));
    const ODataVectorInfo& v = vec->vectorInfo;
    EXPECT_EQ(v.memRegionID, mem);
    EXPECT_EQ(v.type, odataSOUND_VECTOR);
    EXPECT_EQ(v.infoOffset, 192u);
    EXPECT_EQ(v.infoSize, sizeof(OSoundInfo));
    EXPECT_EQ(v.maxNumData, 2u);
    EXPECT_EQ(v.numData, 0u);
    EXPECT_EQ(v.totalSize, 192u + 2 * 64 + 2 * 256);
    EXPECT_EQ(vec->GetInfo(0)->dataOffset, 192u + 2 * 64);
    EXPECT_EQ(vec->GetInfo(1)->dataOffset, 192u + 2 * 64 + 256);
    EXPECT_EQ(vec->GetInfo(1)->maxDataSize, 256u);
    EXPECT_EQ(vec->GetInfo(1)->dataSize, 0u);
    EXPECT_EQ(vec->GetInfo(0)->type, odataSOUND);
    EXPECT_EQ(vec->GetInfo(0)->format, osoundformatUNDEF);
    EXPECT_EQ(vec->GetData(1), reinterpret_cast<byte*>(vec) + 192 + 2 * 64 + 256);
    // A command vector's ID is not a sound vector's, nor the other way round.
    EXPECT_EQ(OPENR::DeleteCommandVectorData(mem), oFAIL);
    EXPECT_EQ(OPENR::DeleteSoundVectorData(mem), oSUCCESS);
    EXPECT_EQ(OPENR::DeleteSoundVectorData(mem), oINVALID_ARG);
}

TEST_F(SoundVectorTest, BadSizesAreRefused) {
    MemoryRegionID mem = 5;
    OSoundVectorData* vec = NULL;
    EXPECT_EQ(OPENR::NewSoundVectorData(0, 256, &mem, &vec), oINVALID_ARG);
    EXPECT_EQ(mem, 0u);
    EXPECT_EQ(OPENR::NewSoundVectorData(1, 256, NULL, &vec), oINVALID_ARG);
    EXPECT_EQ(OPENR::NewSoundVectorData(1, 64u << 20, &mem, &vec), oNO_MEMORY);
    EXPECT_EQ(vec, static_cast<OSoundVectorData*>(NULL));
}

TEST(SoundControlTest, SpeakerAndMicRequestsAreTakenOnOpenedPrimitives) {
    OPrimitiveID speaker = 0, mic = 0;
    ASSERT_EQ(OPENR::OpenPrimitive("PRM:/r1/c1/c2/c3/s1-Speaker:S1", &speaker), oSUCCESS);
    ASSERT_EQ(OPENR::OpenPrimitive("PRM:/r1/c1/c2/c3/m1-Mic:M1", &mic), oSUCCESS);
    EXPECT_EQ(OPENR::ControlPrimitive(speaker, oprmreqSPEAKER_MUTE_ON, 0, 0, 0, 0), oSUCCESS);
    EXPECT_EQ(OPENR::ControlPrimitive(speaker, oprmreqSPEAKER_MUTE_OFF, 0, 0, 0, 0), oSUCCESS);
    OPrimitiveControl_SpeakerVolume loud(ospkvol10dB), too_loud(0xf700);
    EXPECT_EQ(
        OPENR::ControlPrimitive(speaker, oprmreqSPEAKER_SET_VOLUME, &loud, sizeof(loud), 0, 0),
        oSUCCESS);
    EXPECT_EQ(OPENR::ControlPrimitive(speaker, oprmreqSPEAKER_SET_VOLUME, &too_loud,
                                      sizeof(too_loud), 0, 0),
              oINVALID_ARG);
    OPrimitiveControl_SpeakerSoundType type(ospksndMONO16K16B), reserved(ospksndSTEREO16K16B);
    EXPECT_EQ(
        OPENR::ControlPrimitive(speaker, oprmreqSPEAKER_SET_SOUND_TYPE, &type, sizeof(type), 0, 0),
        oSUCCESS);
    EXPECT_EQ(OPENR::ControlPrimitive(speaker, oprmreqSPEAKER_SET_SOUND_TYPE, &reserved,
                                      sizeof(reserved), 0, 0),
              oINVALID_ARG);
    OPrimitiveControl_SpeakerSoundType got(ospksndMONO8K8B);
    EXPECT_EQ(
        OPENR::ControlPrimitive(speaker, oprmreqSPEAKER_GET_SOUND_TYPE, 0, 0, &got, sizeof(got)),
        oSUCCESS);
    EXPECT_EQ(got.type, ospksndMONO16K16B);
    EXPECT_EQ(OPENR::ControlPrimitive(mic, oprmreqMIC_OMNI, 0, 0, 0, 0), oSUCCESS);
    EXPECT_EQ(OPENR::ControlPrimitive(mic, oprmreqSPEAKER_MUTE_ON, 0, 0, 0, 0), oINVALID_ARG);
    EXPECT_EQ(OPENR::ClosePrimitive(mic), oSUCCESS);
    EXPECT_EQ(OPENR::ControlPrimitive(mic, oprmreqMIC_OMNI, 0, 0, 0, 0), oINVALID_PRIMITIVE_ID);
    // Put back what other tests in this process may expect.
    OPrimitiveControl_SpeakerSoundType back(ospksndMONO8K8B);
    OPENR::ControlPrimitive(speaker, oprmreqSPEAKER_SET_SOUND_TYPE, &back, sizeof(back), 0, 0);
    EXPECT_EQ(OPENR::ClosePrimitive(speaker), oSUCCESS);
}

// ---------------------------------------------------------------------------
// OVirtualRobotAudioComm
// ---------------------------------------------------------------------------

const Selector CONTROL = 4, READY = 5, CONNECT = 6, NOTIFY = 7;

// A sound object: a subject wired to the speaker, sending its prepared
// vectors whenever the speaker asserts ready, and an observer of the mic.
class AudioTest : public ::testing::Test {
protected:
    static AudioTest* self;

    void SetUp() override {
        self = this;
        aperios::SetActiveKernel(&kernel);
        me = kernel.AddObject("sound", "<test>");
        kernel.SetEntry(me, CONTROL, Control, "Control");
        kernel.SetEntry(me, READY, Ready, "Ready");
        kernel.SetEntry(me, CONNECT, Connect, "Connect");
        kernel.SetEntry(me, NOTIFY, Notify, "Notify");
        subject = std::make_unique<OSubject>();
        subject->SetReadyEntry(OServiceEntry(me, READY));
        observer = std::make_unique<OObserver>();
        observer->SetNotifyEntry(OServiceEntry(me, NOTIFY));
        audio = std::make_unique<VirtualAudio>(kernel);
        audio_oid = audio->Install();
        audio->SetSpeakerSink([this](const SpeakerEvent& e) { played.push_back(e); });
        ASSERT_EQ(OPENR::OpenPrimitive("PRM:/r1/c1/c2/c3/s1-Speaker:S1", &speaker), oSUCCESS);
        ASSERT_EQ(OPENR::OpenPrimitive("PRM:/r1/c1/c2/c3/m1-Mic:M1", &mic), oSUCCESS);
    }
    void TearDown() override {
        audio.reset();
        subject.reset();
        observer.reset();
        for (RCRegion* r : regions) r->RemoveReference();
        aperios::SetActiveKernel(nullptr);
        std::filesystem::remove(wav_path);
    }

    void ConnectSpeaker() {
        OConnectMessage connect(oconnectcmdCONNECT);
        connect.entry = OServiceEntry(me, CONTROL);
        std::snprintf(connect.subName, sizeof(connect.subName), "Sound.Speaker.OSoundVectorData.S");
        auto speaker_service =
            kernel.FindService("OVirtualRobotAudioComm.Speaker.OSoundVectorData.O");
        ASSERT_TRUE(speaker_service.has_value());
        kernel.Call(speaker_service->oid, speaker_service->selector, &connect, sizeof(connect),
                    nullptr, 0);
        ASSERT_EQ(subject->NumberOfObservers(), 1);
    }
    void ConnectMic() {
        auto mic_service = kernel.FindService("OVirtualRobotAudioComm.Mic.OSoundVectorData.S");
        ASSERT_TRUE(mic_service.has_value());
        OConnectMessage connect(oconnectcmdCONNECT);
        connect.entry = *mic_service;
        std::snprintf(connect.subName, sizeof(connect.subName), "%s",
                      "OVirtualRobotAudioComm.Mic.OSoundVectorData.S");
        kernel.Call(me, CONNECT, &connect, sizeof(connect), nullptr, 0);
        ASSERT_EQ(observer->NumberOfSubjects(), 1);
    }
    void Start() {
        OReasonMessage start(oreasonBOOT);
        kernel.Call(audio_oid, oentrySTART, &start, sizeof(start), nullptr, 0);
    }

    static void Control(void* msg) {
        self->subject->ControlHandler(*static_cast<OControlMessage*>(msg));
    }
    static void Ready(void* msg) {
        auto* m = static_cast<OReadyMessage*>(msg);
        self->subject->ReadyHandler(*m);
        if (m->command != objcommCMD_ASSERT_READY) return;
        self->ready_at.push_back(self->kernel.Now());
        // The first ready takes two vectors, as Sony's SoundPlay primes two.
        for (int k = 0; k < (self->ready_at.size() == 1 ? 2 : 1); ++k) {
            if (self->next < self->regions.size())
                self->subject->SetData(self->regions[self->next++]);
        }
        self->subject->NotifyObservers();
    }
    static void Connect(void* msg) {
        self->observer->ConnectHandler(*static_cast<OConnectMessage*>(msg));
    }
    static void Notify(void* msg) {
        ONotifyEvent event;
        self->observer->NotifyHandler(*static_cast<ONotifyMessage*>(msg), &event);
        auto* v = reinterpret_cast<OSoundVectorData*>(event.RCData(0)->Base());
        const OSoundInfo* info = v->GetInfo(0);
        self->heard_at.push_back(self->kernel.Now());
        self->heard_info.push_back(*info);
        self->heard.insert(self->heard.end(), v->GetData(0), v->GetData(0) + info->dataSize);
        self->observer->AssertReady();
    }

    // A one-element vector of bytes of sound in format f.
    void AddSound(const WavFormat& f, const std::vector<std::uint8_t>& bytes,
                  OSoundFormat format = osoundformatPCM) {
        MemoryRegionID id;
        OSoundVectorData* v = nullptr;
        ASSERT_EQ(OPENR::NewSoundVectorData(1, bytes.size(), &id, &v), oSUCCESS);
        v->SetNumData(1);
        OSoundInfo* info = v->GetInfo(0);
        info->Set(odataSOUND_VECTOR, speaker, bytes.size());
        info->format = format;
        info->channel = f.channels;
        info->samplingRate = static_cast<word>(f.rate);
        info->bitsPerSample = f.bits;
        std::memcpy(v->GetData(0), bytes.data(), bytes.size());
        regions.push_back(new RCRegion(id, 0, v, v->vectorInfo.totalSize));
    }

    Kernel kernel{aperios::KernelOptions{10}};
    OID me, audio_oid;
    std::unique_ptr<OSubject> subject;
    std::unique_ptr<OObserver> observer;
    std::unique_ptr<VirtualAudio> audio;
    OPrimitiveID speaker = 0, mic = 0;
    std::vector<RCRegion*> regions;
    std::size_t next = 0;
    std::vector<Micros> ready_at;
    std::vector<SpeakerEvent> played;
    std::vector<Micros> heard_at;
    std::vector<OSoundInfo> heard_info;
    std::vector<std::uint8_t> heard;
    std::filesystem::path wav_path = TempPath("speaker.wav");
};

AudioTest* AudioTest::self = nullptr;

TEST_F(AudioTest, SpeakerPlaysBackToBackAndAsksWhenOneHasPlayed) {
    const WavFormat mono8k{1, 8000, 8};
    for (int i = 0; i < 4; ++i) AddSound(mono8k, std::vector<std::uint8_t>(256, 0));
    ConnectSpeaker();
    Start();
    kernel.RunUntil(200000);
    // 256 bytes at 8000 Hz 8-bit mono: 32 ms each, the second queued behind
    // the first, the next sent when one has played.
    ASSERT_EQ(played.size(), 4u);
    for (std::size_t i = 0; i < played.size(); ++i) {
        EXPECT_EQ(played[i].duration, 32000);
        EXPECT_EQ(played[i].bytes, 256u);
        if (i > 0) {
            EXPECT_EQ(played[i].at, played[i - 1].at + 32000) << i;
        }
    }
    ASSERT_GE(ready_at.size(), 4u);
    // Ready reaches the subject one message later than the sound's end.
    EXPECT_GE(ready_at[1] - played[0].at, 32000);
    EXPECT_LT(ready_at[1] - played[0].at, 32100);
    EXPECT_GE(ready_at[2] - played[0].at, 64000);
    EXPECT_LT(ready_at[2] - played[0].at, 64100);
}

// Every buffer that has played is answered with a ready, even when the ready for the one
// before went unanswered: Sony's BallTrackingHead sends LOST.WAV only on the ready after
// FOUND.WAV's last buffer.
TEST_F(AudioTest, SpeakerIsReadyAfterTheLastBufferToo) {
    const WavFormat mono8k{1, 8000, 8};
    for (int i = 0; i < 2; ++i) AddSound(mono8k, std::vector<std::uint8_t>(256, 0));
    ConnectSpeaker();
    Start();
    kernel.RunUntil(200000);
    ASSERT_EQ(played.size(), 2u);
    // At connect, after the first buffer (nothing more to send), after the second.
    ASSERT_EQ(ready_at.size(), 3u);
    EXPECT_GE(ready_at[2] - played[0].at, 64000);
    EXPECT_LT(ready_at[2] - played[0].at, 64100);
}

// On the robot the speaker runs before any program starts: its first ready
// goes out when a subject connects, not when the audio object starts.
TEST_F(AudioTest, SpeakerIsReadyOnceASubjectConnects) {
    ConnectSpeaker();
    kernel.Drain();
    EXPECT_EQ(ready_at.size(), 1u);
}

TEST_F(AudioTest, SixteenBitSoundLastsItsOwnLength) {
    AddSound(WavFormat{1, 16000, 16}, std::vector<std::uint8_t>(1024, 0));
    AddSound(WavFormat{1, 16000, 16}, std::vector<std::uint8_t>(3200, 0));
    ConnectSpeaker();
    Start();
    kernel.RunUntil(500000);
    ASSERT_EQ(played.size(), 2u);
    EXPECT_EQ(played[0].duration, 32000);   // 512 samples at 16 kHz
    EXPECT_EQ(played[1].duration, 100000);  // 1600 samples
}

TEST_F(AudioTest, SpeakerWavHoldsWhatPlayedInItsOwnFormat) {
    std::string error;
    ASSERT_TRUE(audio->SetSpeakerWav(wav_path.string(), &error)) << error;
    // Signed 8-bit samples, as the speaker takes them.
    std::vector<std::uint8_t> a(256), b(256);
    for (int i = 0; i < 256; ++i) {
        a[i] = static_cast<std::uint8_t>(i);
        b[i] = static_cast<std::uint8_t>(255 - i);
    }
    AddSound(WavFormat{1, 8000, 8}, a);
    AddSound(WavFormat{1, 8000, 8}, b);
    ConnectSpeaker();
    Start();
    kernel.RunUntil(100000);
    audio->Finish();
    WavData wav;
    ASSERT_TRUE(openr::sound::ReadWav(wav_path.string(), &wav, &error)) << error;
    EXPECT_EQ(wav.format, (WavFormat{1, 8000, 8}));
    ASSERT_EQ(wav.samples.size(), 512u);
    // WAVE's 8-bit samples are offset binary: signed 0 is 128.
    EXPECT_EQ(wav.samples[0], 0x80);
    EXPECT_EQ(wav.samples[1], 0x81);
    EXPECT_EQ(wav.samples[256], static_cast<std::uint8_t>(255 ^ 0x80));
}

TEST_F(AudioTest, SpeakerWavTakesTheFirstSoundsFormatAndLeavesOthersOut) {
    std::string error;
    ASSERT_TRUE(audio->SetSpeakerWav(wav_path.string(), &error)) << error;
    AddSound(WavFormat{1, 16000, 16}, std::vector<std::uint8_t>(1024, 7));
    AddSound(WavFormat{1, 8000, 8}, std::vector<std::uint8_t>(256, 1));
    AddSound(WavFormat{1, 16000, 16}, std::vector<std::uint8_t>(1024, 9));
    ConnectSpeaker();
    Start();
    kernel.RunUntil(200000);
    ASSERT_EQ(played.size(), 3u);  // all three play, in time
    WavData wav;
    ASSERT_TRUE(openr::sound::ReadWav(wav_path.string(), &wav, &error)) << error;
    EXPECT_EQ(wav.format, (WavFormat{1, 16000, 16}));
    ASSERT_EQ(wav.samples.size(), 2048u);
    EXPECT_EQ(wav.samples[0], 7);
    EXPECT_EQ(wav.samples[2047], 9);
}

TEST_F(AudioTest, SoundItCannotPlayIsSkippedAndTheRunGoesOn) {
    AddSound(WavFormat{2, 16000, 16}, std::vector<std::uint8_t>(2048, 0));  // stereo
    AddSound(WavFormat{1, 22050, 16}, std::vector<std::uint8_t>(1024, 0));  // rate
    AddSound(WavFormat{1, 8000, 8}, std::vector<std::uint8_t>(256, 0), osoundformatSMF);
    AddSound(WavFormat{1, 8000, 8}, std::vector<std::uint8_t>(256, 0));  // good
    ConnectSpeaker();
    Start();
    kernel.RunUntil(200000);
    ASSERT_EQ(played.size(), 1u);
    EXPECT_EQ(played[0].format, (WavFormat{1, 8000, 8}));
    EXPECT_GE(ready_at.size(), 3u);
}

TEST_F(AudioTest, MicSendsFiveTwelveStereoSamplesEvery32ms) {
    // 1.5 vectors of sound: a ramp on the left, its negative on the right.
    std::vector<std::uint8_t> stereo;
    for (int i = 0; i < 768; ++i) {
        for (int side = 0; side < 2; ++side) {
            std::int16_t v = static_cast<std::int16_t>(side == 0 ? i : -i);
            stereo.push_back(static_cast<std::uint8_t>(v & 0xff));
            stereo.push_back(static_cast<std::uint8_t>((v >> 8) & 0xff));
        }
    }
    audio->SetMicSamples(stereo);
    ConnectMic();
    Start();
    observer->AssertReady();
    kernel.RunUntil(3 * 32000 + 1000);
    ASSERT_EQ(heard_at.size(), 3u);
    for (std::size_t i = 0; i < heard_at.size(); ++i) {
        EXPECT_EQ(heard_at[i] / 1000, static_cast<Micros>(32 * (i + 1))) << i;
        const OSoundInfo& info = heard_info[i];
        EXPECT_EQ(info.type, odataSOUND);
        EXPECT_EQ(info.primitiveID, mic);
        EXPECT_EQ(info.frameNumber, 1 + 4 * i);
        EXPECT_EQ(info.dataSize, 2048u);
        EXPECT_EQ(info.format, osoundformatPCM);
        EXPECT_EQ(info.channel, osoundchannelSTEREO);
        EXPECT_EQ(info.samplingRate, 16000);
        EXPECT_EQ(info.bitsPerSample, 16);
    }
    ASSERT_EQ(heard.size(), 3u * 2048);
    EXPECT_TRUE(std::equal(stereo.begin(), stereo.end(), heard.begin()));
    // After the sound's end, silence.
    EXPECT_TRUE(std::all_of(heard.begin() + static_cast<std::ptrdiff_t>(stereo.size()), heard.end(),
                            [](std::uint8_t b) { return b == 0; }));
}

TEST(MicWavTest, MonoIsHeardOnBothChannelsAndOtherFormatsAreRefused) {
    auto path = TempPath("mic.wav");
    WriteBytes(path, WavFile(WavFormat{1, 16000, 16}, {0x34, 0x12, 0x78, 0x56}));
    std::vector<std::uint8_t> stereo;
    std::string error;
    ASSERT_TRUE(VirtualAudio::ReadMicWav(path.string(), &stereo, &error)) << error;
    EXPECT_EQ(stereo, (std::vector<std::uint8_t>{0x34, 0x12, 0x34, 0x12, 0x78, 0x56, 0x78, 0x56}));
    WriteBytes(path, WavFile(WavFormat{1, 8000, 8}, {1, 2}));
    EXPECT_FALSE(VirtualAudio::ReadMicWav(path.string(), &stereo, &error));
    EXPECT_EQ(error, path.string() +
                         ": the mic hears 16000 Hz 16-bit PCM, mono or stereo; this file is "
                         "8000 Hz 8-bit mono");
    std::filesystem::remove(path);
}

}  // namespace
