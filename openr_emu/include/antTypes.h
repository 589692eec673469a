// antTypes.h: the scalar types and return codes of ANT, the network stack
// (IPStack) of the AIBO.
//
// Sony declares int32 and uint32 as long; Types.h already gives them the
// robot's 32 bits, so they are taken from there rather than redeclared. The
// numeric values of antError are the robot's: programs print and compare them.
#ifndef _antTypes_H_
#define _antTypes_H_

#include <OID.h>
#include <Types.h>
#include <antIOStream.h>

typedef int boolean;

#ifndef FALSE
#define FALSE 0
#define TRUE 1
#endif

typedef OID antObjectID;

enum antError {
    ANT_SUCCESS = 0,
    ANT_FAIL = 1,
    ANT_NOMEMORY = 2,
    ANT_INVALIDPTR = 3,
    ANT_NO_STATE_TRANSITION = 4,
    ANT_SDU_BADRANGE = 5,
    ANT_SDU_NOMORE_DATACELL = 6,
    ANT_SDU_NOOWNER = 7,
    ANT_SDUPOOL_ALLOCATED = 8,
    ANT_SDUPOOL_NOTASSIGNED = 9,
    ANT_QUEUE_EMPTY = 10,
    ANT_QUEUE_STATE = 11,
    ANT_QUEUE_CLOSED = 12,
    ANT_QUEUE_REJECTED = 13,
    ANT_QUEUE_BLOCKED = 14,
    ANT_INVALIDMODULEID = 15,
    ANT_TMR_TYPE_INVALID = 16,
    ANT_TMR_MAXNMBR_REACHED = 17,
    ANT_NOMESSAGES = 18,
    ANT_NAMING_ENTRY_EXISTS = 19,
    ANT_NAMING_NO_SUCH_NAME = 20,
    ANT_NAMING_NAME_INVALID = 21,
    ANT_REGISTRY_DUPLICATE_KEY = 22,
    ANT_REGISTRY_NO_KEY = 23,
    ANT_REGISTRY_WRONG_TYPE = 24,
    ANT_REGISTRY_INVALID_KEY = 25,
    ANT_REGISTRY_INVALID_VALUE = 26,
    ANT_ENDPOINT_NOFACTORY = 27,
    ANT_NOT_INITIALIZED = 28,
    ANT_INITIALIZING = 29
};

enum antNotification { ANT_SDUMEMORY_AVAILABLE = (1 << 0) };

/* The name of an antError value, e.g. "ANT_FAIL". */
const char* antErrorString(antError error);
OSTREAM& operator<<(OSTREAM& os, antError error);

#endif
