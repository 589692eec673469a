// R4000/: Sony's MIPS-only headers; the emulator needs none, but the -I folder must exist.
