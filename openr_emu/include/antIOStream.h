// antIOStream.h: the stream type ANT's print functions write to.
//
// Sony picked between <iostream.h>, its own lstream and std::ostream; with gcc
// it is always std::ostream, and that is all the emulator supports.
#ifndef _ANTIOSTREAM_H_DEFINED_
#define _ANTIOSTREAM_H_DEFINED_

#include <iostream>

#define OSTREAM std::ostream
#define COUT std::cout
#define CIN std::cin

#endif
