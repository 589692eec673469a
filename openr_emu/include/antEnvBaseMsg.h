// antEnvBaseMsg.h: antStackRef, the address of a network stack, and antEnvMsg,
// the base of every message a program sends to it.
//
// A program sends a message either synchronously (Call: the reply is written
// back into the message) or asynchronously (Send: the stack later sends the
// message back to the sender's selector, where antEnvMsg::Receive recovers it).
#ifndef _antEnvBaseMsg_H_
#define _antEnvBaseMsg_H_

#include <TID.h>
#include <antModuleRef.h>
#include <antTypes.h>

/* The raw message a reply entry receives. antEnvMsg.h defines it for mCOOP; it
 * is set here too so that this header also stands alone. */
#ifndef ANTENVMSG
#define ANTENVMSG void*
#endif

/* The stack's entry points. */
enum { Entry_antEnv_Initialize = 0, Entry_antEnv_HartBeat, Entry_antEnv_External, antEnv_numEntries };

class MAV_Dispatcher;

class antStackRef {
public:
    antStackRef() : disp(0) { oid.MakeInvalid(); }
    antStackRef(const antStackRef& ref_) : oid(ref_.oid), disp(ref_.disp) {}
    antStackRef(const OID& oid_) : oid(oid_), disp(0) {}
    antStackRef(const MAV_Dispatcher* disp_) : disp((MAV_Dispatcher*)disp_) { oid.MakeInvalid(); }
    /* Looks the stack up by its registered name, usually "IPStack". */
    antStackRef(char* name_);
    antStackRef& operator=(const antStackRef& ref_) {
        oid = ref_.oid;
        disp = ref_.disp;
        return *this;
    }
    ~antStackRef();

    OID& get_oid() { return oid; }
    MAV_Dispatcher* get_disp() { return disp; }

    bool IsValid() { return oid.IsValid() || disp != 0; }

private:
    OID oid;
    MAV_Dispatcher* disp;
};

enum antEnvMsgInvocation { ANTENVMSG_SEND = 0, ANTENVMSG_CALL };

/* Where the reply to a sent message goes: the sender and its selector. */
class antEnvMsgContInfo : public TID {
public:
    antEnvMsgContInfo() : TID() {}
    antEnvMsgContInfo(TID& _tid) : TID(_tid) {}
    antEnvMsgContInfo(OID _target, uint32 _selector) : TID() {
        mailer = _target;
        value = _selector;
    }

    OID GetOID() { return TID::GetMailer(); }
    uint32 GetSelector() { return TID::GetValue(); }
};

struct antEnvMsg {
public:
    Selector dstSelector;
    antModuleRef dstModule; /* a null ref addresses the environment itself */
    int32 dstOperation;
    OID sender;
    int32 msgSize;
    antEnvMsgInvocation invocationType;
    antEnvMsgContInfo contInfo;
    void* continuation; /* the program's own cookie, carried to the reply */

public:
    antEnvMsg() {}
    antEnvMsg(antEnvMsg& _msg) { CopyFrom(_msg); }
    antEnvMsg(int32 _operation, Selector _selector = Entry_antEnv_External)
        : dstSelector(_selector), dstOperation(_operation) {}
    antEnvMsg(antModuleRef _module, int32 _operation, Selector _selector = Entry_antEnv_External)
        : dstSelector(_selector), dstModule(_module), dstOperation(_operation) {}

    antEnvMsg& operator=(antEnvMsg& _msg) {
        CopyFrom(_msg);
        return *this;
    }

    /* Answers a message received from the stack. */
    antError Reply();

    /* Sends the message of _msgSize bytes to the stack; the reply arrives at
     * _selector of _sender. */
    antError Send(antStackRef _target, OID& _sender, int32 _selector, int _msgSize);
    /* Sends the message of _msgSize bytes to the stack and waits for the reply,
     * which overwrites the message. */
    antError Call(antStackRef _dest, int _msgSize);
    /* The message a reply entry was called with. */
    static antEnvMsg* Receive(ANTENVMSG _msg);

    int32 GetOperation() { return dstOperation; }
    OID& GetSender() { return sender; }

private:
    void CopyFrom(antEnvMsg& _msg) {
        dstSelector = _msg.dstSelector;
        dstModule = _msg.dstModule;
        dstOperation = _msg.dstOperation;
        sender = _msg.sender;
        msgSize = _msg.msgSize;
        invocationType = _msg.invocationType;
        contInfo = _msg.contInfo;
        continuation = _msg.continuation;
    }

    static boolean myOIDValid;
    static OID myOID;
};

#endif
