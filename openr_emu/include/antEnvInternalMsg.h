// antEnvInternalMsg.h: the messages a program sends to the ANT environment
// itself: create an endpoint, create or destroy a shared buffer, and set up the
// stack's registry before it starts.
//
// Each carries an antError the stack fills in; it is the first field after the
// antEnvMsg header in all but the two parameter messages.
#ifndef _antEnvInternalMsg_H_
#define _antEnvInternalMsg_H_

#include <string.h>

#include <antEnvBaseMsg.h>
#include <antSharedBuffer.h>

/* Operations on Entry_antEnv_External. */
enum {
    antEnv_Operation_CreateEndpoint = -1,
    antEnv_Operation_CreateSharedBuffer = -2,
    antEnv_Operation_DestroySharedBuffer = -3
};

/* Operations on Entry_antEnv_Initialize. */
enum {
    antEnv_Operation_InitSetParam = -1,
    antEnv_Operation_InitStart = -2,
    antEnv_Operation_InitGetParam = -3
};

/* Asks for an endpoint of one of the EndpointType_ kinds; moduleRef names it. */
struct antEnvCreateEndpointMsg : public antEnvMsg {
public:
    antError error;
    int32 protocol;
    int32 poolSize;
    antModuleRef moduleRef;

public:
    antEnvCreateEndpointMsg() : antEnvMsg() {}
    antEnvCreateEndpointMsg(int32 _protocol, int32 _poolSize = 0)
        : antEnvMsg(antEnv_Operation_CreateEndpoint, Entry_antEnv_External),
          protocol(_protocol), poolSize(_poolSize) {}

    antError Reply(antError _error) {
        error = _error;
        return antEnvMsg::Reply();
    }
};

/* Asks for a shared buffer of size bytes. */
struct antEnvCreateSharedBufferMsg : public antEnvMsg {
public:
    antError error;
    uint32 size;
    antSharedBuffer buffer;

public:
    antEnvCreateSharedBufferMsg() : antEnvMsg() {}
    antEnvCreateSharedBufferMsg(uint32 _size)
        : antEnvMsg(antEnv_Operation_CreateSharedBuffer, Entry_antEnv_External), size(_size) {}

    antError Reply(antError _error) {
        error = _error;
        return antEnvMsg::Reply();
    }
};

/* Gives a shared buffer back. */
struct antEnvDestroySharedBufferMsg : public antEnvMsg {
public:
    antError error;
    antSharedBuffer buffer;

public:
    antEnvDestroySharedBufferMsg() : antEnvMsg() {}
    antEnvDestroySharedBufferMsg(antSharedBuffer& _buffer)
        : antEnvMsg(antEnv_Operation_DestroySharedBuffer, Entry_antEnv_External),
          buffer(_buffer) {}

    antError Reply(antError _error) {
        error = _error;
        return antEnvMsg::Reply();
    }
};

#define ANTENV_KEY_LENGTH_MAX 32
#define ANTENV_VALUE_LENGTH_MAX 32

enum { antEnv_InitParam_Int32 = -1, antEnv_InitParam_String = -2 };

/* Sets one registry parameter of the stack, an integer or a string. */
struct antEnvInitSetParamMsg : public antEnvMsg {
public:
    int32 paramType;
    char key[ANTENV_KEY_LENGTH_MAX];
    union {
        char str[ANTENV_VALUE_LENGTH_MAX];
        int32 i32;
    } value;
    antError error;

public:
    antEnvInitSetParamMsg() : antEnvMsg() {}
    antEnvInitSetParamMsg(const char* _key, int32 _value)
        : antEnvMsg(antEnv_Operation_InitSetParam, Entry_antEnv_Initialize),
          paramType(antEnv_InitParam_Int32) {
        strncpy(key, _key, ANTENV_KEY_LENGTH_MAX);
        value.i32 = _value;
    }
    antEnvInitSetParamMsg(const char* _key, const char* _value)
        : antEnvMsg(antEnv_Operation_InitSetParam, Entry_antEnv_Initialize),
          paramType(antEnv_InitParam_String) {
        strncpy(key, _key, ANTENV_KEY_LENGTH_MAX);
        strncpy(value.str, _value, ANTENV_VALUE_LENGTH_MAX);
    }

    antError Reply(antError _error) {
        error = _error;
        return antEnvMsg::Reply();
    }
    antEnvInitSetParamMsg& operator=(antEnvInitSetParamMsg& _msg) {
        antEnvMsg::operator=(_msg);
        paramType = _msg.paramType;
        memcpy(key, _msg.key, sizeof(key));
        memcpy(&value, &_msg.value, sizeof(value));
        error = _msg.error;
        return *this;
    }
};

/* Reads one registry parameter of the stack. */
struct antEnvInitGetParamMsg : public antEnvMsg {
public:
    int32 paramType;
    char key[ANTENV_KEY_LENGTH_MAX];
    union {
        char str[ANTENV_VALUE_LENGTH_MAX];
        int32 i32;
    } value;
    antError error;

public:
    antEnvInitGetParamMsg() : antEnvMsg() {}
    antEnvInitGetParamMsg(const char* _key)
        : antEnvMsg(antEnv_Operation_InitGetParam, Entry_antEnv_Initialize) {
        strncpy(key, _key, ANTENV_KEY_LENGTH_MAX);
    }

    antError Reply(antError _error) {
        error = _error;
        return antEnvMsg::Reply();
    }
    antEnvInitGetParamMsg& operator=(antEnvInitGetParamMsg& _msg) {
        antEnvMsg::operator=(_msg);
        paramType = _msg.paramType;
        memcpy(key, _msg.key, sizeof(key));
        memcpy(&value, &_msg.value, sizeof(value));
        error = _msg.error;
        return *this;
    }
};

/* Starts the stack once its parameters are set. */
struct antEnvInitStartMsg : public antEnvMsg {
public:
    antError error;

public:
    antEnvInitStartMsg() : antEnvMsg(antEnv_Operation_InitStart, Entry_antEnv_Initialize) {}

    antError Reply(antError _error) {
        error = _error;
        return antEnvMsg::Reply();
    }
};

#endif
