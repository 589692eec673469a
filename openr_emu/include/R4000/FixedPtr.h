// FixedPtr.h: The kernel's fixed-address pages.
//
// Aperios' own internals, which robot code has no use for on the emulator; the
// name exists, with Sony's includes, so that code including it still compiles.
#ifndef FixedPtr_h_DEFINED
#define FixedPtr_h_DEFINED

#endif  // FixedPtr_h_DEFINED
