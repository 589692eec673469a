#include <stdio.h>
#include <string.h>
#include <OPENR/OSyslog.h>
#include <OPENR/OPENRAPI.h>
#include <OPENR/core_macro.h>
#include <EndpointTypes.h>
#include <TCPEndpointMsg.h>
#include "Console.h"
#include "entry.h"

static const char* const PROMPT = "aibo> ";

Console::Console()
    : sendData_(0), recvData_(0), lineLength_(0), outLength_(0), sending_(false),
      connected_(false), closeAfterSend_(false), commands_(0) {}

OStatus Console::DoInit(const OSystemEvent& event)
{
    NEW_ALL_SUBJECT_AND_OBSERVER;
    REGISTER_ALL_ENTRY;
    SET_ALL_READY_AND_NOTIFY_ENTRY;
    stack_ = antStackRef("IPStack");
    antEnvCreateSharedBufferMsg send(CONSOLE_BUFFER_SIZE * 2);
    send.Call(stack_, sizeof(send));
    antEnvCreateSharedBufferMsg recv(CONSOLE_BUFFER_SIZE);
    recv.Call(stack_, sizeof(recv));
    if (send.error != ANT_SUCCESS || recv.error != ANT_SUCCESS) {
        OSYSLOG1((osyslogERROR, "Console: no shared buffers (antError %d)", send.error));
        return oFAIL;
    }
    sendBuffer_ = send.buffer;
    sendBuffer_.Map();
    sendData_ = (byte*)sendBuffer_.GetAddress();
    recvBuffer_ = recv.buffer;
    recvBuffer_.Map();
    recvData_ = (byte*)recvBuffer_.GetAddress();
    return oSUCCESS;
}

OStatus Console::DoStart(const OSystemEvent& event)
{
    Listen();
    OSYSPRINT(("Console: on TCP port %d\n", CONSOLE_PORT));
    return oSUCCESS;
}

OStatus Console::DoStop(const OSystemEvent& event)
{
    OSYSPRINT(("Console: %d commands\n", commands_));
    return oSUCCESS;
}

OStatus Console::DoDestroy(const OSystemEvent& event)
{
    DELETE_ALL_SUBJECT_AND_OBSERVER;
    return oSUCCESS;
}

void Console::Listen()
{
    antEnvCreateEndpointMsg create(EndpointType_TCP, CONSOLE_BUFFER_SIZE * 2);
    create.Call(stack_, sizeof(create));
    if (create.error != ANT_SUCCESS) {
        OSYSLOG1((osyslogERROR, "Console: no TCP endpoint (antError %d)", create.error));
        return;
    }
    endpoint_ = create.moduleRef;
    TCPEndpointListenMsg listen(endpoint_, IP_ADDR_ANY, CONSOLE_PORT);
    listen.Send(stack_, myOID_, Extra_Entry[entryListenCont], sizeof(listen));
}

void Console::ListenCont(ANTENVMSG msg)
{
    TCPEndpointListenMsg* listen = (TCPEndpointListenMsg*)antEnvMsg::Receive(msg);
    if (listen->error != TCP_SUCCESS) {
        OSYSLOG1((osyslogERROR, "Console: listen failed (%d)", listen->error));
        return;
    }
    connected_ = true;
    closeAfterSend_ = false;
    lineLength_ = 0;
    Say("AIBO ERS-210 console; type help\r\n");
    Say(PROMPT);
    Receive();
}

void Console::Receive()
{
    TCPEndpointReceiveMsg receive(endpoint_, recvData_, 1, CONSOLE_BUFFER_SIZE);
    receive.Send(stack_, myOID_, Extra_Entry[entryReceiveCont], sizeof(receive));
}

void Console::ReceiveCont(ANTENVMSG msg)
{
    TCPEndpointReceiveMsg* receive = (TCPEndpointReceiveMsg*)antEnvMsg::Receive(msg);
    if (!connected_) return;
    if (receive->error != TCP_SUCCESS) {
        Close();
        return;
    }
    for (int i = 0; i < receive->sizeMin; i++) {
        char c = (char)recvData_[i];
        if (c == '\r') continue;
        if (c == '\n') {
            line_[lineLength_] = 0;
            lineLength_ = 0;
            Command(line_);
            if (closeAfterSend_) return;
        } else if (lineLength_ < CONSOLE_BUFFER_SIZE - 1) {
            line_[lineLength_++] = c;
        }
    }
    Receive();
}

void Console::Command(char* line)
{
    char reply[256];
    commands_++;
    if (strcmp(line, "help") == 0) {
        Say("help, time, battery, ip, echo TEXT, quit\r\n");
    } else if (strcmp(line, "time") == 0) {
        SystemTime now;
        GetSystemTime(&now);
        snprintf(reply, sizeof(reply), "time %lu.%06lu s\r\n", (unsigned long)now.seconds,
                 (unsigned long)now.useconds);
        Say(reply);
    } else if (strcmp(line, "battery") == 0) {
        OPowerStatus power;
        OPENR::GetPowerStatus(&power);
        snprintf(reply, sizeof(reply), "battery %d %%, %.1f C\r\n",
                 (int)power.remainingCapacity, power.temperature / 10.0 - 273.15);
        Say(reply);
    } else if (strcmp(line, "ip") == 0) {
        antEnvInitGetParamMsg ip("ETHER_IP");
        ip.Call(stack_, sizeof(ip));
        snprintf(reply, sizeof(reply), "ip %s\r\n",
                 ip.error == ANT_SUCCESS ? ip.value.str : "unknown");
        Say(reply);
    } else if (strncmp(line, "echo ", 5) == 0) {
        snprintf(reply, sizeof(reply), "%s\r\n", line + 5);
        Say(reply);
    } else if (strcmp(line, "quit") == 0) {
        Say("bye\r\n");
        closeAfterSend_ = true;
        if (!sending_) Close();
        return;
    } else if (line[0] != 0) {
        snprintf(reply, sizeof(reply), "unknown command: %.200s (try help)\r\n", line);
        Say(reply);
    }
    Say(PROMPT);
}

void Console::Say(const char* text)
{
    int n = (int)strlen(text);
    if (outLength_ + n > (int)sizeof(out_)) n = (int)sizeof(out_) - outLength_;
    memcpy(out_ + outLength_, text, n);
    outLength_ += n;
    Flush();
}

void Console::Flush()
{
    if (sending_ || outLength_ == 0 || !connected_) return;
    memcpy(sendData_, out_, outLength_);
    TCPEndpointSendMsg send(endpoint_, sendData_, outLength_);
    send.Send(stack_, myOID_, Extra_Entry[entrySendCont], sizeof(send));
    outLength_ = 0;
    sending_ = true;
}

void Console::SendCont(ANTENVMSG msg)
{
    TCPEndpointSendMsg* send = (TCPEndpointSendMsg*)antEnvMsg::Receive(msg);
    sending_ = false;
    if (send->error != TCP_SUCCESS) {
        Close();
        return;
    }
    if (outLength_ > 0) {
        Flush();
    } else if (closeAfterSend_) {
        Close();
    }
}

void Console::Close()
{
    if (!connected_) return;
    connected_ = false;
    outLength_ = 0;
    TCPEndpointCloseMsg close(endpoint_);
    close.Send(stack_, myOID_, Extra_Entry[entryCloseCont], sizeof(close));
}

void Console::CloseCont(ANTENVMSG msg)
{
    // Ready for the next person.
    Listen();
}
