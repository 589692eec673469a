// ObserverInfo.h: the old name of OObserverInfo.h; Sony's SDK warns when it is used.
#warning class name ObserverInfo has changed to OObserverInfo.
#include <OPENR/OObserverInfo.h>
