// OObserverVector.h: the old name of OObserver, kept for programs that use it.
#ifndef _OObserverVector_h_DEFINED
#define _OObserverVector_h_DEFINED

#include <OPENR/OObserver.h>

typedef OObserver OObserverVector;

#endif /* _OObserverVector_h_DEFINED */
