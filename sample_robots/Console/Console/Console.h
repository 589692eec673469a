// Console: a telnet-style console on the robot's network, as the era's teams
// had one for a person at a PC: `telnet ROBOT 2323` (nc works too), one
// client at a time, a prompt, a command a line:
//   help                 the commands
//   time                 the robot's clock (GetSystemTime)
//   battery              remaining capacity and temperature (OPENR::GetPowerStatus)
//   ip                   the robot's address (the stack's ETHER_IP)
//   echo TEXT            TEXT back
//   quit                 the console closes the connection
// Lines end with LF or CR LF; a line longer than the buffer is cut.
#ifndef Console_h_DEFINED
#define Console_h_DEFINED

#include <OPENR/OObject.h>
#include <OPENR/OSubject.h>
#include <OPENR/OObserver.h>
#include <ant.h>
#include "def.h"

const int CONSOLE_PORT = 2323;
const int CONSOLE_BUFFER_SIZE = 1024;

class Console : public OObject {
public:
    Console();
    virtual ~Console() {}

    OSubject*  subject[numOfSubject];
    OObserver* observer[numOfObserver];

    virtual OStatus DoInit   (const OSystemEvent& event);
    virtual OStatus DoStart  (const OSystemEvent& event);
    virtual OStatus DoStop   (const OSystemEvent& event);
    virtual OStatus DoDestroy(const OSystemEvent& event);

    void ListenCont (ANTENVMSG msg);
    void ReceiveCont(ANTENVMSG msg);
    void SendCont   (ANTENVMSG msg);
    void CloseCont  (ANTENVMSG msg);

private:
    void Listen();
    void Receive();
    void Say(const char* text);  // queued after what is being sent
    void Flush();
    void Close();
    void Command(char* line);

    antStackRef     stack_;
    antModuleRef    endpoint_;
    antSharedBuffer sendBuffer_, recvBuffer_;
    byte*           sendData_;
    byte*           recvData_;
    char            line_[CONSOLE_BUFFER_SIZE];
    int             lineLength_;
    char            out_[CONSOLE_BUFFER_SIZE * 2];
    int             outLength_;
    bool            sending_;
    bool            connected_;
    bool            closeAfterSend_;
    int             commands_;
};

#endif
