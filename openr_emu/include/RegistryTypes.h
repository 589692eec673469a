// RegistryTypes.h: The registry's types.
//
// Aperios' own internals, which robot code has no use for on the emulator; the
// name exists, with Sony's includes, so that code including it still compiles.
#ifndef _RegistryTypes_h_DEFINED
#define _RegistryTypes_h_DEFINED

#endif  // _RegistryTypes_h_DEFINED
