#include <stdio.h>
#include <string.h>
#include <OPENR/OSyslog.h>
#include <OPENR/core_macro.h>
#include <EndpointTypes.h>
#include <TCPEndpointMsg.h>
#include <UDPEndpointMsg.h>
#include "NetEcho.h"
#include "entry.h"

NetEcho::NetEcho() : udpData(0), udpOpen(false), port(NETECHO_PORT)
{
    for (int i = 0; i < NETECHO_CONNECTIONS; i++) {
        connection[i].state = NETECHO_IDLE;
        connection[i].sendData = 0;
        connection[i].recvData = 0;
        connection[i].echoed = 0;
    }
}

OStatus NetEcho::DoInit(const OSystemEvent& event)
{
    NEW_ALL_SUBJECT_AND_OBSERVER;
    REGISTER_ALL_ENTRY;
    SET_ALL_READY_AND_NOTIFY_ENTRY;

    ipstack = antStackRef("IPStack");
    ReadPort();
    for (int i = 0; i < NETECHO_CONNECTIONS; i++) {
        if (!NewBuffer(&connection[i].sendBuffer, &connection[i].sendData) ||
            !NewBuffer(&connection[i].recvBuffer, &connection[i].recvData)) {
            return oFAIL;
        }
    }
    if (!NewBuffer(&udpBuffer, &udpData)) return oFAIL;
    return oSUCCESS;
}

OStatus NetEcho::DoStart(const OSystemEvent& event)
{
    for (int i = 0; i < NETECHO_CONNECTIONS; i++) Listen(i);

    antEnvCreateEndpointMsg create(EndpointType_UDP, NETECHO_BUFFER_SIZE);
    create.Call(ipstack, sizeof(create));
    if (create.error != ANT_SUCCESS) {
        OSYSLOG1((osyslogERROR, "NetEcho: no UDP endpoint (antError %d)", create.error));
        return oSUCCESS;
    }
    udpEndpoint = create.moduleRef;
    UDPEndpointBindMsg bind(udpEndpoint, IP_ADDR_ANY, port);
    bind.Call(ipstack, sizeof(bind));
    if (bind.error != UDP_SUCCESS) {
        OSYSLOG1((osyslogERROR, "NetEcho: UDP bind failed (%d)", bind.error));
        return oSUCCESS;
    }
    udpOpen = true;
    UdpReceive();
    OSYSPRINT(("NetEcho: echoing on TCP and UDP port %d\n", port));
    return oSUCCESS;
}

OStatus NetEcho::DoStop(const OSystemEvent& event)
{
    for (int i = 0; i < NETECHO_CONNECTIONS; i++) {
        if (connection[i].state != NETECHO_IDLE) {
            TCPEndpointCloseMsg close(connection[i].endpoint);
            close.Call(ipstack, sizeof(close));
            connection[i].state = NETECHO_IDLE;
        }
    }
    if (udpOpen) {
        UDPEndpointCloseMsg close(udpEndpoint);
        close.Call(ipstack, sizeof(close));
        udpOpen = false;
    }
    return oSUCCESS;
}

OStatus NetEcho::DoDestroy(const OSystemEvent& event)
{
    DELETE_ALL_SUBJECT_AND_OBSERVER;
    return oSUCCESS;
}

bool NetEcho::NewBuffer(antSharedBuffer* buffer, byte** data)
{
    antEnvCreateSharedBufferMsg create(NETECHO_BUFFER_SIZE);
    create.Call(ipstack, sizeof(create));
    if (create.error != ANT_SUCCESS) {
        OSYSLOG1((osyslogERROR, "NetEcho: no shared buffer (antError %d)", create.error));
        return false;
    }
    *buffer = create.buffer;
    buffer->Map();
    *data = (byte*)buffer->GetAddress();
    return true;
}

void NetEcho::ReadPort()
{
    FILE* fp = fopen("/MS/OPEN-R/MW/CONF/NETECHO.CFG", "r");
    if (fp == 0) return;
    char line[128];
    while (fgets(line, sizeof(line), fp) != 0) {
        int value;
        if (sscanf(line, "PORT %d", &value) == 1 && value > 0 && value < 65536) port = value;
    }
    fclose(fp);
}

void NetEcho::Listen(int index)
{
    antEnvCreateEndpointMsg create(EndpointType_TCP, NETECHO_BUFFER_SIZE * 2);
    create.Call(ipstack, sizeof(create));
    if (create.error != ANT_SUCCESS) {
        OSYSLOG1((osyslogERROR, "NetEcho: no TCP endpoint (antError %d)", create.error));
        return;
    }
    connection[index].endpoint = create.moduleRef;
    connection[index].echoed = 0;

    TCPEndpointListenMsg listen(connection[index].endpoint, IP_ADDR_ANY, port);
    listen.continuation = (void*)index;
    listen.Send(ipstack, myOID_, Extra_Entry[entryListenCont], sizeof(listen));
    connection[index].state = NETECHO_LISTENING;
}

void NetEcho::ListenCont(ANTENVMSG msg)
{
    TCPEndpointListenMsg* listen = (TCPEndpointListenMsg*)antEnvMsg::Receive(msg);
    int index = (int)listen->continuation;
    if (listen->error != TCP_SUCCESS) {
        OSYSLOG1((osyslogERROR, "NetEcho: listen %d failed (%d)", index, listen->error));
        Close(index);
        return;
    }
    char address[16];
    OSYSPRINT(("NetEcho: connection %d from %s:%d\n", index,
               listen->fAddress.GetAsString(address), listen->fPort));
    connection[index].state = NETECHO_CONNECTED;
    Receive(index);
}

void NetEcho::Receive(int index)
{
    TCPEndpointReceiveMsg receive(connection[index].endpoint, connection[index].recvData,
                                  1, NETECHO_BUFFER_SIZE);
    receive.continuation = (void*)index;
    receive.Send(ipstack, myOID_, Extra_Entry[entryReceiveCont], sizeof(receive));
}

void NetEcho::ReceiveCont(ANTENVMSG msg)
{
    TCPEndpointReceiveMsg* receive = (TCPEndpointReceiveMsg*)antEnvMsg::Receive(msg);
    int index = (int)receive->continuation;
    if (receive->error != TCP_SUCCESS) {
        // TCP_CONNECTION_CLOSED: the client is done.
        OSYSPRINT(("NetEcho: connection %d ends after %d bytes (%d)\n", index,
                   connection[index].echoed, receive->error));
        Close(index);
        return;
    }
    int size = receive->sizeMin;
    memcpy(connection[index].sendData, connection[index].recvData, size);
    TCPEndpointSendMsg send(connection[index].endpoint, connection[index].sendData, size);
    send.continuation = (void*)index;
    send.Send(ipstack, myOID_, Extra_Entry[entrySendCont], sizeof(send));
    connection[index].echoed += size;
}

void NetEcho::SendCont(ANTENVMSG msg)
{
    TCPEndpointSendMsg* send = (TCPEndpointSendMsg*)antEnvMsg::Receive(msg);
    int index = (int)send->continuation;
    if (send->error != TCP_SUCCESS) {
        OSYSLOG1((osyslogERROR, "NetEcho: send on %d failed (%d)", index, send->error));
        Close(index);
        return;
    }
    Receive(index);
}

void NetEcho::Close(int index)
{
    if (connection[index].state == NETECHO_IDLE ||
        connection[index].state == NETECHO_CLOSING) return;
    TCPEndpointCloseMsg close(connection[index].endpoint);
    close.continuation = (void*)index;
    close.Send(ipstack, myOID_, Extra_Entry[entryCloseCont], sizeof(close));
    connection[index].state = NETECHO_CLOSING;
}

void NetEcho::CloseCont(ANTENVMSG msg)
{
    TCPEndpointCloseMsg* close = (TCPEndpointCloseMsg*)antEnvMsg::Receive(msg);
    int index = (int)close->continuation;
    if (connection[index].state != NETECHO_CLOSING) return;
    connection[index].state = NETECHO_IDLE;
    Listen(index);
}

void NetEcho::UdpReceive()
{
    UDPEndpointReceiveMsg receive(udpEndpoint, udpData, NETECHO_BUFFER_SIZE);
    receive.Send(ipstack, myOID_, Extra_Entry[entryUdpReceiveCont], sizeof(receive));
}

void NetEcho::UdpReceiveCont(ANTENVMSG msg)
{
    UDPEndpointReceiveMsg* receive = (UDPEndpointReceiveMsg*)antEnvMsg::Receive(msg);
    if (!udpOpen) return;
    if (receive->error != UDP_SUCCESS) {
        OSYSLOG1((osyslogERROR, "NetEcho: UDP receive failed (%d)", receive->error));
        UdpReceive();
        return;
    }
    UDPEndpointSendMsg send(udpEndpoint, receive->address, receive->port, udpData,
                            receive->size);
    send.Send(ipstack, myOID_, Extra_Entry[entryUdpSendCont], sizeof(send));
}

void NetEcho::UdpSendCont(ANTENVMSG msg)
{
    UDPEndpointSendMsg* send = (UDPEndpointSendMsg*)antEnvMsg::Receive(msg);
    if (!udpOpen) return;
    if (send->error != UDP_SUCCESS) {
        OSYSLOG1((osyslogERROR, "NetEcho: UDP send failed (%d)", send->error));
    }
    UdpReceive();
}
