// TcpStream: the benchmark's robot for TCP between robots. The robot whose
// address ends in .101 connects to the one at .102 on port 5600 and sends
// 4096-byte blocks as fast as its stack takes them (the next when the last is
// answered); the other listens and receives, and prints
// "TcpStream: received N bytes at T s" each 64 KiB (T: the robot's time).
#ifndef TcpStream_h_DEFINED
#define TcpStream_h_DEFINED

#include <OPENR/OObject.h>
#include <OPENR/OSubject.h>
#include <OPENR/OObserver.h>
#include <ant.h>
#include <IPAddress.h>
#include "def.h"

class TcpStream : public OObject {
public:
    TcpStream() : bytes_(0), data_(0), sender_(false), open_(false) {}
    virtual ~TcpStream() {}

    OSubject*  subject[numOfSubject];
    OObserver* observer[numOfObserver];

    virtual OStatus DoInit   (const OSystemEvent& event);
    virtual OStatus DoStart  (const OSystemEvent& event);
    virtual OStatus DoStop   (const OSystemEvent& event);
    virtual OStatus DoDestroy(const OSystemEvent& event);

    void ConnectCont(ANTENVMSG msg);
    void SendCont   (ANTENVMSG msg);
    void ReceiveCont(ANTENVMSG msg);

private:
    void Send();
    void Receive();

    antStackRef     stack_;
    antModuleRef    endpoint_;
    antSharedBuffer buffer_;
    IPAddress       peer_;
    long            bytes_;
    byte*           data_;
    bool            sender_;
    bool            open_;
};

#endif
