// antSharedBuffer.h: the header programs include for antSharedBuffer.
#ifndef _antSharedBuffer_H_
#define _antSharedBuffer_H_

#include <antTypes.h>
#include <antSharedBufferDef.h>

#endif
