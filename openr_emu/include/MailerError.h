// MailerError.h: message-queue errors of the Aperios mailer.
#ifndef _MailerError_h_DEFINED
#define _MailerError_h_DEFINED
#include <SystemError.h>
#define sTIDCANNOTBECREATED (SystemErrorBase + 1)
#define sINVALIDTID (SystemErrorBase + 2)
#define sTIDNOTFOUND (SystemErrorBase + 3)
#define sFULLMSGQENTRY (SystemErrorBase + 4)
#define sFULLEVENTENTRY (SystemErrorBase + 5)
#endif
