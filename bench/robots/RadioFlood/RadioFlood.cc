#include <string.h>
#include <OPENR/OSyslog.h>
#include <OPENR/core_macro.h>
#include <EndpointTypes.h>
#include <UDPEndpointMsg.h>
#include "RadioFlood.h"
#include "entry.h"

static const int FLOOD_PORT = 5500;
static const int FLOOD_SIZE = 100;

OStatus RadioFlood::DoInit(const OSystemEvent& event)
{
    NEW_ALL_SUBJECT_AND_OBSERVER;
    REGISTER_ALL_ENTRY;
    SET_ALL_READY_AND_NOTIFY_ENTRY;
    stack_ = antStackRef("IPStack");
    antEnvCreateSharedBufferMsg buffer(FLOOD_SIZE * 2);
    buffer.Call(stack_, sizeof(buffer));
    if (buffer.error != ANT_SUCCESS) return oFAIL;
    buffer_ = buffer.buffer;
    buffer_.Map();
    data_ = (byte*)buffer_.GetAddress();
    memset(data_, 'r', FLOOD_SIZE);

    antEnvCreateEndpointMsg create(EndpointType_UDP, FLOOD_SIZE * 4);
    create.Call(stack_, sizeof(create));
    if (create.error != ANT_SUCCESS) return oFAIL;
    endpoint_ = create.moduleRef;
    UDPEndpointBindMsg bind(endpoint_, IP_ADDR_ANY, FLOOD_PORT);
    bind.Call(stack_, sizeof(bind));
    if (bind.error != UDP_SUCCESS) return oFAIL;
    antEnvInitGetParamMsg ip("ETHER_IP");
    ip.Call(stack_, sizeof(ip));
    antEnvInitGetParamMsg mask("ETHER_NETMASK");
    mask.Call(stack_, sizeof(mask));
    uint32 a = IPAddress(ip.value.str).Address();
    uint32 m = IPAddress(mask.value.str).Address();
    broadcast_ = IPAddress((a & m) | ~m);
    open_ = true;
    return oSUCCESS;
}

OStatus RadioFlood::DoStart(const OSystemEvent& event)
{
    Receive();
    Send();
    return oSUCCESS;
}

OStatus RadioFlood::DoStop(const OSystemEvent& event)
{
    OSYSPRINT(("RadioFlood: sent %d received %d\n", sent_, received_));
    open_ = false;
    return oSUCCESS;
}

OStatus RadioFlood::DoDestroy(const OSystemEvent& event)
{
    DELETE_ALL_SUBJECT_AND_OBSERVER;
    return oSUCCESS;
}

void RadioFlood::Send()
{
    UDPEndpointSendMsg send(endpoint_, broadcast_, FLOOD_PORT, data_, FLOOD_SIZE);
    send.Send(stack_, myOID_, Extra_Entry[entrySendCont], sizeof(send));
}

void RadioFlood::SendCont(ANTENVMSG msg)
{
    UDPEndpointSendMsg* send = (UDPEndpointSendMsg*)antEnvMsg::Receive(msg);
    if (!open_) return;
    if (send->error == UDP_SUCCESS) sent_++;
    Send();
}

void RadioFlood::Receive()
{
    UDPEndpointReceiveMsg receive(endpoint_, data_ + FLOOD_SIZE, FLOOD_SIZE);
    receive.Send(stack_, myOID_, Extra_Entry[entryReceiveCont], sizeof(receive));
}

void RadioFlood::ReceiveCont(ANTENVMSG msg)
{
    UDPEndpointReceiveMsg* receive = (UDPEndpointReceiveMsg*)antEnvMsg::Receive(msg);
    if (!open_) return;
    if (receive->error == UDP_SUCCESS) received_++;
    Receive();
}
