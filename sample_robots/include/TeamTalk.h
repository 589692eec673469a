// TeamTalk: the sample team's messages between teammates over the wireless
// LAN, as the era's teams sent them: one UDP endpoint on TEAMTALK_PORT,
// datagrams broadcast to the team's subnet (each team has its own, so the
// other team's robots never hear them), text lines a person can read in a
// capture. The object that uses it names two Extra entries of its stub for
// the stack's answers and passes them in; one send is in flight at a time,
// and a message asked for while one is in flight is skipped (a sighting is
// stale by the next one anyway).
//
// The message: "BALL <sender's address> <image> <bearing deg> <elevation deg>".
#ifndef TeamTalk_h_DEFINED
#define TeamTalk_h_DEFINED

#include <stdio.h>
#include <string.h>
#include <OPENR/OSyslog.h>
#include <EndpointTypes.h>
#include <UDPEndpointMsg.h>
#include <ant.h>

const int TEAMTALK_PORT = 5400;
const int TEAMTALK_SIZE = 128;

struct TeamSighting {
    char sender[16];
    int image;
    double bearingDeg;
    double elevationDeg;
};

class TeamTalk {
public:
    TeamTalk() : open_(false), sending_(false), sent_(0), heard_(0), data_(0) {}

    // In DoInit: the stack, the endpoint on TEAMTALK_PORT, a buffer.
    bool Open(const char* who) {
        who_ = who;
        stack_ = antStackRef("IPStack");
        antEnvCreateSharedBufferMsg buffer(TEAMTALK_SIZE * 2);
        buffer.Call(stack_, sizeof(buffer));
        if (buffer.error != ANT_SUCCESS) return Fail("no shared buffer", buffer.error);
        buffer_ = buffer.buffer;
        buffer_.Map();
        data_ = (byte*)buffer_.GetAddress();

        antEnvCreateEndpointMsg create(EndpointType_UDP, TEAMTALK_SIZE * 4);
        create.Call(stack_, sizeof(create));
        if (create.error != ANT_SUCCESS) return Fail("no UDP endpoint", create.error);
        endpoint_ = create.moduleRef;
        UDPEndpointBindMsg bind(endpoint_, IP_ADDR_ANY, TEAMTALK_PORT);
        bind.Call(stack_, sizeof(bind));
        if (bind.error != UDP_SUCCESS) return Fail("bind failed", bind.error);

        // The team's subnet broadcast, from the robot's own address and mask.
        antEnvInitGetParamMsg ip("ETHER_IP");
        ip.Call(stack_, sizeof(ip));
        antEnvInitGetParamMsg mask("ETHER_NETMASK");
        mask.Call(stack_, sizeof(mask));
        if (ip.error != ANT_SUCCESS || mask.error != ANT_SUCCESS) {
            return Fail("no ETHER_IP or ETHER_NETMASK", ip.error);
        }
        strncpy(self_, ip.value.str, sizeof(self_) - 1);
        self_[sizeof(self_) - 1] = 0;
        uint32 a = IPAddress(ip.value.str).Address();
        uint32 m = IPAddress(mask.value.str).Address();
        broadcast_ = IPAddress((a & m) | ~m);
        open_ = true;
        return true;
    }

    // Sends a sighting to the teammates; the answer comes to sendCont.
    void Tell(OID self, Selector sendCont, int image, double bearingDeg, double elevationDeg) {
        if (!open_ || sending_) return;
        int n = snprintf((char*)data_, TEAMTALK_SIZE, "BALL %s %d %.1f %.1f", self_, image,
                         bearingDeg, elevationDeg);
        UDPEndpointSendMsg send(endpoint_, broadcast_, TEAMTALK_PORT, data_, n);
        send.Send(stack_, self, sendCont, sizeof(send));
        sending_ = true;
        sent_++;
    }

    void SendCont(ANTENVMSG msg) {
        UDPEndpointSendMsg* send = (UDPEndpointSendMsg*)antEnvMsg::Receive(msg);
        sending_ = false;
        if (send->error != UDP_SUCCESS) {
            OSYSLOG1((osyslogERROR, "%s: team message not sent (%d)", who_, send->error));
        }
    }

    // Asks for the next message; it comes to receiveCont.
    void Listen(OID self, Selector receiveCont) {
        if (!open_) return;
        UDPEndpointReceiveMsg receive(endpoint_, data_ + TEAMTALK_SIZE, TEAMTALK_SIZE - 1);
        receive.Send(stack_, self, receiveCont, sizeof(receive));
    }

    // A received message as a sighting; false for anything else (or our own).
    bool Heard(ANTENVMSG msg, TeamSighting* out) {
        UDPEndpointReceiveMsg* receive = (UDPEndpointReceiveMsg*)antEnvMsg::Receive(msg);
        if (receive->error != UDP_SUCCESS) return false;
        char text[TEAMTALK_SIZE];
        memcpy(text, receive->buffer, receive->size);
        text[receive->size] = 0;
        if (sscanf(text, "BALL %15s %d %lf %lf", out->sender, &out->image, &out->bearingDeg,
                   &out->elevationDeg) != 4) {
            return false;
        }
        if (strcmp(out->sender, self_) == 0) return false;
        heard_++;
        return true;
    }

    int Sent() const { return sent_; }
    int HeardCount() const { return heard_; }

private:
    bool Fail(const char* what, int code) {
        OSYSLOG1((osyslogERROR, "%s: team talk off: %s (%d)", who_, what, code));
        return false;
    }

    const char* who_;
    antStackRef stack_;
    antModuleRef endpoint_;
    antSharedBuffer buffer_;
    IPAddress broadcast_;
    char self_[16];
    bool open_;
    bool sending_;
    int sent_;
    int heard_;
    byte* data_;
};

#endif
