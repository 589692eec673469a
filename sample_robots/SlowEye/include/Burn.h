// Burn: a fixed amount of integer work, standing for what a real vision or
// motion module computes. One pass walks a 16 KB table (the size of a layer
// of the image) with a data-dependent mix, so no compiler can drop it.
#ifndef Burn_h_DEFINED
#define Burn_h_DEFINED

const int BURN_TABLE = 4096;

inline unsigned int Burn(int passes)
{
    static unsigned int table[BURN_TABLE];
    unsigned int h = 2166136261u;
    for (int p = 0; p < passes; p++) {
        for (int i = 0; i < BURN_TABLE; i++) {
            h = (h ^ (table[i] + i)) * 16777619u;
            table[(i * 7 + (h & 15)) % BURN_TABLE] = h >> 3;
        }
    }
    return h;
}

#endif
