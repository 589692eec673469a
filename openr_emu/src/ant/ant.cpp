// libantMCOOP: the program's side of ANT, the AIBO's network stack, for
// objects in the mCOOP metaspace.
//
// As on the robot, the stack is an object ("IPStack", the emulator's system
// object in openr_emu/src/net) and every request is an mCOOP message to it:
// Call runs the stack's entry at once and the reply overwrites the message;
// Send queues the message, and the stack later sends it back, with its
// results filled in, to the sender's selector, through the scheduler.
//
// Without a stack object (a kernel that installed none) every message fails
// the way the robot reports a failed request: the call returns ANT_FAIL and
// the message's error field reads the stack's failure code. ANT_FAIL,
// TCP_FAIL, UDP_FAIL and DNS_FAIL are all 1, so one value serves every
// message. Each such call logs one warning the first time.
#include <MCOOP.h>
#include <OPENR/OSyslog.h>
#include <TCPEndpointMsg.h>
#include <ant.h>

#include <cstdio>
#include <cstring>
#include <string>

#include "aperios/first_time.h"

namespace ant_emu {
namespace {

// The one path for requests that find no stack: a warning the first time
// each call is made, then ANT_FAIL.
antError NoStack(const char* call) {
    static aperios::FirstTime first;
    if (first(call)) {
        osyslog(osyslogWARNING, "%s: no network stack (IPStack) is running", call);
    }
    return ANT_FAIL;
}

bool IsEnvironmentMsg(const antEnvMsg& msg) { return msg.dstModule == antModuleRef(); }

// Writes the failure into the message's error field, as the stack's Reply(error)
// would. The two registry-parameter messages keep error last; every other
// message has it right after the antEnvMsg header. A message shorter than its
// size claims is left alone.
void FailMessage(antEnvMsg& msg, int msg_size) {
    size_t size = msg_size < 0 ? 0 : static_cast<size_t>(msg_size);
    if (msg.dstSelector == Entry_antEnv_Initialize && IsEnvironmentMsg(msg)) {
        if (msg.dstOperation == antEnv_Operation_InitSetParam &&
            size >= sizeof(antEnvInitSetParamMsg)) {
            static_cast<antEnvInitSetParamMsg&>(msg).error = ANT_FAIL;
            return;
        }
        if (msg.dstOperation == antEnv_Operation_InitGetParam &&
            size >= sizeof(antEnvInitGetParamMsg)) {
            static_cast<antEnvInitGetParamMsg&>(msg).error = ANT_FAIL;
            return;
        }
    }
    if (msg.dstSelector == Entry_antEnv_External && IsEnvironmentMsg(msg) &&
        msg.dstOperation == antEnv_Operation_CreateSharedBuffer &&
        size >= sizeof(antEnvCreateSharedBufferMsg)) {
        // A program that ignores the error must not map a stale address.
        antEnvCreateSharedBufferMsg& create = static_cast<antEnvCreateSharedBufferMsg&>(msg);
        create.buffer = antSharedBuffer();
    }
    if (size >= sizeof(antEnvMsg) + sizeof(antError)) {
        const antError error = ANT_FAIL;
        std::memcpy(reinterpret_cast<char*>(&msg) + sizeof(antEnvMsg), &error, sizeof(error));
    }
}

// Messages of more than this are not requests any program builds; the stack
// would refuse them, so they are refused here before they are copied.
const int MAX_MESSAGE = 64 * 1024;

bool SizeOk(int msg_size) {
    return msg_size >= static_cast<int>(sizeof(antEnvMsg)) && msg_size <= MAX_MESSAGE;
}

}  // namespace
}  // namespace ant_emu

using ant_emu::FailMessage;
using ant_emu::NoStack;
using ant_emu::SizeOk;

// --- antStackRef ----------------------------------------------------------------------

antStackRef::antStackRef(char* name_) : disp(0) {
    oid.MakeInvalid();
    OID found;
    if (name_ != 0 && Find(name_, &found) == sSUCCESS) {
        oid = found;
    } else {
        NoStack("antStackRef(name)");
    }
}

antStackRef::~antStackRef() {}

// --- antEnvMsg ------------------------------------------------------------------------

boolean antEnvMsg::myOIDValid = 0;
OID antEnvMsg::myOID;

// The stack's side: a called message is answered in place, a sent one goes
// back to the selector its sender named.
antError antEnvMsg::Reply() {
    if (!SizeOk(msgSize)) return ANT_INVALIDPTR;
    sError status = invocationType == ANTENVMSG_CALL
                        ? ::Reply(this, static_cast<size_t>(msgSize))
                        : ::Send(contInfo.GetOID(), contInfo.GetSelector(), this,
                                 static_cast<size_t>(msgSize));
    return status == sSUCCESS ? ANT_SUCCESS : ANT_FAIL;
}

antError antEnvMsg::Send(antStackRef _target, OID& _sender, int32 _selector, int _msgSize) {
    sender = _sender;
    msgSize = _msgSize;
    invocationType = ANTENVMSG_SEND;
    contInfo = antEnvMsgContInfo(_sender, static_cast<uint32>(_selector));
    if (!_target.IsValid() || !SizeOk(_msgSize)) {
        FailMessage(*this, _msgSize);
        return _target.IsValid() ? ANT_INVALIDPTR : NoStack("antEnvMsg::Send");
    }
    sError status = ::Send(_target.get_oid(), dstSelector, this, static_cast<size_t>(_msgSize));
    return status == sSUCCESS ? ANT_SUCCESS : ANT_FAIL;
}

antError antEnvMsg::Call(antStackRef _dest, int _msgSize) {
    msgSize = _msgSize;
    invocationType = ANTENVMSG_CALL;
    WhoAmI(&sender);
    if (!_dest.IsValid() || !SizeOk(_msgSize)) {
        FailMessage(*this, _msgSize);
        return _dest.IsValid() ? ANT_INVALIDPTR : NoStack("antEnvMsg::Call");
    }
    sError status = ::Call(_dest.get_oid(), dstSelector, this, static_cast<size_t>(_msgSize), this,
                           static_cast<size_t>(_msgSize));
    return status == sSUCCESS ? ANT_SUCCESS : ANT_FAIL;
}

antEnvMsg* antEnvMsg::Receive(ANTENVMSG _msg) { return static_cast<antEnvMsg*>(_msg); }

// --- antSharedBuffer ------------------------------------------------------------------

// Every object shares the emulator's address space, so mapping a buffer is
// finding its region's base. A copy of the descriptor already mapped maps
// to the same place; mapping it again is the program's mistake and says so.
antError antSharedBuffer::Map() {
    void* address = 0;
    if (AttachMemoryRegion(region, MEMPROTINFO_RW, &address) != sSUCCESS || address == 0) {
        osyslog(osyslogERROR, "antSharedBuffer::Map: no such buffer (region %lu)",
                static_cast<unsigned long>(region));
        return ANT_INVALIDPTR;
    }
    if (base == address) {
        osyslog(osyslogWARNING, "antSharedBuffer::Map: buffer (region %lu) is already mapped",
                static_cast<unsigned long>(region));
        return ANT_FAIL;
    }
    base = address;
    return ANT_SUCCESS;
}

antError antSharedBuffer::UnMap() {
    if (base == 0) return ANT_FAIL;
    base = 0;
    return ANT_SUCCESS;
}

// --- printing -------------------------------------------------------------------------

const char* antErrorString(antError error) {
    static const char* const names[] = {
        "ANT_SUCCESS",
        "ANT_FAIL",
        "ANT_NOMEMORY",
        "ANT_INVALIDPTR",
        "ANT_NO_STATE_TRANSITION",
        "ANT_SDU_BADRANGE",
        "ANT_SDU_NOMORE_DATACELL",
        "ANT_SDU_NOOWNER",
        "ANT_SDUPOOL_ALLOCATED",
        "ANT_SDUPOOL_NOTASSIGNED",
        "ANT_QUEUE_EMPTY",
        "ANT_QUEUE_STATE",
        "ANT_QUEUE_CLOSED",
        "ANT_QUEUE_REJECTED",
        "ANT_QUEUE_BLOCKED",
        "ANT_INVALIDMODULEID",
        "ANT_TMR_TYPE_INVALID",
        "ANT_TMR_MAXNMBR_REACHED",
        "ANT_NOMESSAGES",
        "ANT_NAMING_ENTRY_EXISTS",
        "ANT_NAMING_NO_SUCH_NAME",
        "ANT_NAMING_NAME_INVALID",
        "ANT_REGISTRY_DUPLICATE_KEY",
        "ANT_REGISTRY_NO_KEY",
        "ANT_REGISTRY_WRONG_TYPE",
        "ANT_REGISTRY_INVALID_KEY",
        "ANT_REGISTRY_INVALID_VALUE",
        "ANT_ENDPOINT_NOFACTORY",
        "ANT_NOT_INITIALIZED",
        "ANT_INITIALIZING",
    };
    const int count = static_cast<int>(sizeof(names) / sizeof(names[0]));
    const int value = static_cast<int>(error);
    return value >= 0 && value < count ? names[value] : "ANT_UNKNOWN_ERROR";
}

OSTREAM& operator<<(OSTREAM& os, antError error) { return os << antErrorString(error); }

OSTREAM& antModuleRef::Print(OSTREAM& _os) const {
    return _os << "antModuleRef(" << static_cast<const void*>(module) << ", " << index << ")";
}

OSTREAM& operator<<(OSTREAM& _os, const antModuleRef& _ref) { return _ref.Print(_os); }

// --- IPAddress ------------------------------------------------------------------------

const IPAddress IP_ADDR_ANY(0u);
const IPAddress IP_ADDR_BROADCAST(0xffffffffu);

IPAddress::IPAddress(byte _b1, byte _b2, byte _b3, byte _b4)
    : address((uint32(_b1) << 24) | (uint32(_b2) << 16) | (uint32(_b3) << 8) | uint32(_b4)) {}

IPAddress::IPAddress(const char* str) : address(0) {
    unsigned int part[4];
    char rest = 0;
    if (str == 0 ||
        std::sscanf(str, "%u.%u.%u.%u%c", &part[0], &part[1], &part[2], &part[3], &rest) != 4) {
        return;
    }
    for (unsigned int p : part) {
        if (p > 255) {
            return;
        }
    }
    address = (part[0] << 24) | (part[1] << 16) | (part[2] << 8) | part[3];
}

char* IPAddress::intToAscii(char* buffer, int number, bool first) const {
    std::sprintf(buffer, first ? "%d" : ".%d", number);
    return buffer + std::strlen(buffer);
}

char* IPAddress::GetAsString(char* buffer) const {
    char* end = buffer;
    for (int shift = 24; shift >= 0; shift -= 8) {
        end = intToAscii(end, static_cast<int>((address >> shift) & 0xff), shift == 24);
    }
    return buffer;
}

OSTREAM& IPAddress::print(OSTREAM& os) const {
    char text[16];
    return os << GetAsString(text);
}
