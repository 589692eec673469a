// NetEcho: an echo server on the robot's network, TCP and UDP, in the style
// of the era's networked OPEN-R programs: endpoints and shared buffers from
// the IPStack, every request sent with a continuation (the connection's
// index) and answered at an Extra entry.
//
// TCP port NETECHO_PORT takes NETECHO_CONNECTIONS clients at once; each line
// of bytes a client sends comes back unchanged. UDP port NETECHO_PORT sends
// every datagram back to where it came from. The port is 7007 unless the
// stick's /MS/OPEN-R/MW/CONF/NETECHO.CFG says otherwise, in a line
// "PORT 80" (so robots of one match can each serve the same port).
#ifndef NetEcho_h_DEFINED
#define NetEcho_h_DEFINED

#include <OPENR/OObject.h>
#include <OPENR/OSubject.h>
#include <OPENR/OObserver.h>
#include <ant.h>
#include "def.h"

const int  NETECHO_PORT        = 7007;  // the default
const int  NETECHO_CONNECTIONS = 4;
const int  NETECHO_BUFFER_SIZE = 2048;

enum NetEchoState {
    NETECHO_IDLE,
    NETECHO_LISTENING,
    NETECHO_CONNECTED,
    NETECHO_CLOSING
};

struct NetEchoConnection {
    antModuleRef    endpoint;
    NetEchoState    state;
    antSharedBuffer sendBuffer;
    byte*           sendData;
    antSharedBuffer recvBuffer;
    byte*           recvData;
    int             echoed;
};

class NetEcho : public OObject {
public:
    NetEcho();
    virtual ~NetEcho() {}

    OSubject*  subject[numOfSubject];
    OObserver* observer[numOfObserver];

    virtual OStatus DoInit   (const OSystemEvent& event);
    virtual OStatus DoStart  (const OSystemEvent& event);
    virtual OStatus DoStop   (const OSystemEvent& event);
    virtual OStatus DoDestroy(const OSystemEvent& event);

    void ListenCont    (ANTENVMSG msg);
    void ReceiveCont   (ANTENVMSG msg);
    void SendCont      (ANTENVMSG msg);
    void CloseCont     (ANTENVMSG msg);
    void UdpReceiveCont(ANTENVMSG msg);
    void UdpSendCont   (ANTENVMSG msg);

private:
    bool NewBuffer(antSharedBuffer* buffer, byte** data);
    void Listen(int index);
    void ReadPort();
    void Receive(int index);
    void Close(int index);
    void UdpReceive();

    antStackRef       ipstack;
    NetEchoConnection connection[NETECHO_CONNECTIONS];
    int port;
    antModuleRef      udpEndpoint;
    antSharedBuffer   udpBuffer;
    byte*             udpData;
    bool              udpOpen;
};

#endif
