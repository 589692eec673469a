// escseqs.h: ANSI terminal escape sequences for colouring the robot's console
// (bold, reset, text colours TC0-9, background colours BC0-9, and named mixes).
// With WITH_DEBUGGER defined they are empty strings, as on the robot.
#ifndef _escseqs_h_DEFINED
#define _escseqs_h_DEFINED

#ifndef WITH_DEBUGGER
#define ESCSEQS_BF "\033[1m"
#define ESCSEQS_RM "\033[0m"
#define ESCSEQS_TC0 "\033[30m"
#define ESCSEQS_TC1 "\033[31m"
#define ESCSEQS_TC2 "\033[32m"
#define ESCSEQS_TC3 "\033[33m"
#define ESCSEQS_TC4 "\033[34m"
#define ESCSEQS_TC5 "\033[35m"
#define ESCSEQS_TC6 "\033[36m"
#define ESCSEQS_TC7 "\033[37m"
#define ESCSEQS_TC8 "\033[38m"
#define ESCSEQS_TC9 "\033[39m"
#define ESCSEQS_BC0 "\033[40m"
#define ESCSEQS_BC1 "\033[41m"
#define ESCSEQS_BC2 "\033[42m"
#define ESCSEQS_BC3 "\033[43m"
#define ESCSEQS_BC4 "\033[44m"
#define ESCSEQS_BC5 "\033[45m"
#define ESCSEQS_BC6 "\033[46m"
#define ESCSEQS_BC7 "\033[47m"
#define ESCSEQS_BC8 "\033[48m"
#define ESCSEQS_BC9 "\033[49m"
#else
#define ESCSEQS_BF ""
#define ESCSEQS_RM ""
#define ESCSEQS_TC0 ""
#define ESCSEQS_TC1 ""
#define ESCSEQS_TC2 ""
#define ESCSEQS_TC3 ""
#define ESCSEQS_TC4 ""
#define ESCSEQS_TC5 ""
#define ESCSEQS_TC6 ""
#define ESCSEQS_TC7 ""
#define ESCSEQS_TC8 ""
#define ESCSEQS_TC9 ""
#define ESCSEQS_BC0 ""
#define ESCSEQS_BC1 ""
#define ESCSEQS_BC2 ""
#define ESCSEQS_BC3 ""
#define ESCSEQS_BC4 ""
#define ESCSEQS_BC5 ""
#define ESCSEQS_BC6 ""
#define ESCSEQS_BC7 ""
#define ESCSEQS_BC8 ""
#define ESCSEQS_BC9 ""
#endif

#define ESCSEQS_ERROR ESCSEQS_TC7 ESCSEQS_BC1
#define ESCSEQS_WARNING ESCSEQS_TC1
#define ESCSEQS_METHOD ESCSEQS_TC2
#define ESCSEQS_ALLOC ESCSEQS_TC0 ESCSEQS_BC3
#define ESCSEQS_RED ESCSEQS_TC0 ESCSEQS_BC1
#define ESCSEQS_GREEN ESCSEQS_TC0 ESCSEQS_BC2
#define ESCSEQS_YELLOW ESCSEQS_TC0 ESCSEQS_BC3
#define ESCSEQS_BLUE ESCSEQS_TC0 ESCSEQS_BC4
#define ESCSEQS_BLACK ESCSEQS_TC0 ESCSEQS_BC0

#define WT_WHITE ESCSEQS_RM
#define WT_BLACK ESCSEQS_TC0
#define WT_RED ESCSEQS_TC1
#define WT_GREEN ESCSEQS_TC2
#define WT_YELLOW ESCSEQS_TC3
#define WT_BLUE ESCSEQS_TC4
#define WT_PINK ESCSEQS_TC5
#define WT_LBLUE ESCSEQS_TC6
#define WT_BKBLACK ESCSEQS_BC0
#define WT_BKRED ESCSEQS_BC1
#define WT_BKGREEN ESCSEQS_BC2
#define WT_BKYELLOW ESCSEQS_BC3
#define WT_BKBLUE ESCSEQS_BC4
#define WT_BKPINK ESCSEQS_BC5
#define WT_BKLBLUE ESCSEQS_BC6
#define WT_BKWHITE ESCSEQS_BC7
#ifndef WITH_DEBUGGER
#define WT_REVERSE "\033[7m"
#define WT_UNREVERSE "\033[27m"
#define WT_ULINE "\033[4m"
#define WT_DLULINE "\033[24m"
#else
#define WT_REVERSE ""
#define WT_UNREVERSE ""
#define WT_ULINE ""
#define WT_DLULINE ""
#endif
#define WT_RESET WT_WHITE

#endif  // _escseqs_h_DEFINED
