// MCOOP/antEnvMsg.h: forwards to the flat antEnvMsg.h (see MCOOP/ant.h).
#include "../antEnvMsg.h"
