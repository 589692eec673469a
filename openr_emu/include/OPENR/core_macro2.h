// core_macro2.h: core_macro.h's macros, for objects that take their name from
// the loader rather than from stub.cfg. The emulator registers every entry by
// the name stub.cfg gives, so the macros are core_macro.h's own.
#ifndef New_core_macro2_h_DEFINED
#define New_core_macro2_h_DEFINED

#include <string>
#include <OPENR/core_macro.h>

#endif  // New_core_macro2_h_DEFINED
