// rng.h: the world's random generator, seeded from outside.
//
// The standard library's engines are portable but its distributions are not
// (libstdc++ and libc++ turn the same bits into different doubles), and the
// world must give the same result bit for bit wherever it runs. So the world
// draws from its own small generator: xoshiro256** seeded through SplitMix64,
// with doubles made from the top 53 bits.
#pragma once

#include <cstdint>

namespace world {

class Rng {
public:
    // Every seed, 0 included, gives a usable, distinct stream.
    explicit Rng(std::uint64_t seed = 0) { Seed(seed); }

    void Seed(std::uint64_t seed);

    // The next 64 random bits.
    std::uint64_t NextU64();

    // A double uniform in [0, 1), a multiple of 2^-53.
    double Uniform01() { return static_cast<double>(NextU64() >> 11) * 0x1.0p-53; }

    // A double uniform in [lo, hi) (lo when lo == hi).
    double Uniform(double lo, double hi) { return lo + (hi - lo) * Uniform01(); }

    // The generator's whole state, for hashing and snapshots.
    const std::uint64_t* State() const { return m_s; }

private:
    std::uint64_t m_s[4] = {0, 0, 0, 0};
};

}  // namespace world
