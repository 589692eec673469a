// The OSYSDEBUG half of syslog_test: this file is built with OPENR_DEBUG.
#define OPENR_DEBUG
#include <OPENR/OSyslog.h>

void DebugPrintWithOpenrDebug(const char* text) { OSYSDEBUG(("%s", text)); }
