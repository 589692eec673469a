// MCOOP/ant.h: Sony keeps ant.h here and adds include/MCOOP to the include
// path; the emulator keeps it flat and forwards from here.
#include "../ant.h"
