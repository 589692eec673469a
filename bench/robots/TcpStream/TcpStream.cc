#include <string.h>
#include <OPENR/OSyslog.h>
#include <OPENR/core_macro.h>
#include <MCOOP.h>
#include <EndpointTypes.h>
#include <TCPEndpointMsg.h>
#include "TcpStream.h"
#include "entry.h"

static const int STREAM_PORT  = 5600;
static const int STREAM_BLOCK = 4096;

OStatus TcpStream::DoInit(const OSystemEvent& event)
{
    NEW_ALL_SUBJECT_AND_OBSERVER;
    REGISTER_ALL_ENTRY;
    SET_ALL_READY_AND_NOTIFY_ENTRY;
    stack_ = antStackRef("IPStack");
    antEnvCreateSharedBufferMsg buffer(STREAM_BLOCK);
    buffer.Call(stack_, sizeof(buffer));
    if (buffer.error != ANT_SUCCESS) return oFAIL;
    buffer_ = buffer.buffer;
    buffer_.Map();
    data_ = (byte*)buffer_.GetAddress();
    memset(data_, 't', STREAM_BLOCK);

    antEnvCreateEndpointMsg create(EndpointType_TCP, STREAM_BLOCK * 4);
    create.Call(stack_, sizeof(create));
    if (create.error != ANT_SUCCESS) return oFAIL;
    endpoint_ = create.moduleRef;

    antEnvInitGetParamMsg ip("ETHER_IP");
    ip.Call(stack_, sizeof(ip));
    uint32 a = IPAddress(ip.value.str).Address();
    sender_ = (a & 0xff) == 101;
    peer_ = IPAddress((a & 0xffffff00) | 102);
    return oSUCCESS;
}

OStatus TcpStream::DoStart(const OSystemEvent& event)
{
    open_ = true;
    if (sender_) {
        TCPEndpointConnectMsg connect(endpoint_, IP_ADDR_ANY, IP_PORT_ANY, peer_, STREAM_PORT);
        connect.Send(stack_, myOID_, Extra_Entry[entryConnectCont], sizeof(connect));
    } else {
        TCPEndpointListenMsg listen(endpoint_, IP_ADDR_ANY, STREAM_PORT);
        listen.Send(stack_, myOID_, Extra_Entry[entryConnectCont], sizeof(listen));
    }
    return oSUCCESS;
}

OStatus TcpStream::DoStop(const OSystemEvent& event)
{
    OSYSPRINT(("TcpStream: %s %ld bytes\n", sender_ ? "sent" : "received", bytes_));
    open_ = false;
    return oSUCCESS;
}

OStatus TcpStream::DoDestroy(const OSystemEvent& event)
{
    DELETE_ALL_SUBJECT_AND_OBSERVER;
    return oSUCCESS;
}

void TcpStream::ConnectCont(ANTENVMSG msg)
{
    // A listen and a connect answer here alike: their error is in the same place.
    TCPEndpointConnectMsg* m = (TCPEndpointConnectMsg*)antEnvMsg::Receive(msg);
    if (!open_) return;
    if (m->error != TCP_SUCCESS) {
        OSYSLOG1((osyslogERROR, "TcpStream: %s failed (%d)", sender_ ? "connect" : "listen",
                  m->error));
        return;
    }
    if (sender_) {
        Send();
    } else {
        Receive();
    }
}

void TcpStream::Send()
{
    TCPEndpointSendMsg send(endpoint_, data_, STREAM_BLOCK);
    send.Send(stack_, myOID_, Extra_Entry[entrySendCont], sizeof(send));
}

void TcpStream::SendCont(ANTENVMSG msg)
{
    TCPEndpointSendMsg* send = (TCPEndpointSendMsg*)antEnvMsg::Receive(msg);
    if (!open_ || send->error != TCP_SUCCESS) return;
    bytes_ += send->size;
    Send();
}

void TcpStream::Receive()
{
    TCPEndpointReceiveMsg receive(endpoint_, data_, 1, STREAM_BLOCK);
    receive.Send(stack_, myOID_, Extra_Entry[entryReceiveCont], sizeof(receive));
}

void TcpStream::ReceiveCont(ANTENVMSG msg)
{
    TCPEndpointReceiveMsg* receive = (TCPEndpointReceiveMsg*)antEnvMsg::Receive(msg);
    if (!open_ || receive->error != TCP_SUCCESS) return;
    long before = bytes_;
    bytes_ += receive->sizeMin;
    // A line each 64 KiB, with the robot's time: a match's robots end with the world, before
    // any DoStop.
    if (bytes_ / 65536 != before / 65536) {
        SystemTime now;
        GetSystemTime(&now);
        OSYSPRINT(("TcpStream: received %ld bytes at %lu.%06lu s\n", bytes_,
                   (unsigned long)now.seconds, (unsigned long)now.useconds));
    }
    Receive();
}
