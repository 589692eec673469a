// antEnvMsg.h: the messages of the ANT environment, for programs running in the
// mCOOP metaspace (all OPEN-R objects).
#ifndef _antEnvMsg_H_
#define _antEnvMsg_H_

#include <MCOOP.h>

#ifndef ANTENVMSG
#define ANTENVMSG void*
#endif

#include <antEnvInternalMsg.h>

#endif
