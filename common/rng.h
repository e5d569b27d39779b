#pragma once
// A small, fast, reproducible random number generator: PCG32 (O'Neill 2014),
// the XSH-RR output function over a 64-bit linear congruential state.
#include <algorithm>
#include <cstdint>

namespace mc {

// ANCHOR: pcg32
struct Pcg32 {
    std::uint64_t state = 0;
    std::uint64_t increment = 1;  // must be odd: selects one of 2^63 streams

    // Seeding by (seed, stream): every pixel or batch of samples can have its
    // own stream, so results do not depend on the order the work is done in.
    explicit Pcg32(std::uint64_t seed = 0x853c49e6748fea9bULL, std::uint64_t stream = 0xda3e39cb94b95bdbULL)
        : increment((stream << 1u) | 1u) {
        next_u32();
        state += seed;
        next_u32();
    }

    std::uint32_t next_u32() {
        const std::uint64_t old = state;
        state = old * 6364136223846793005ULL + increment;
        const auto xorshifted = static_cast<std::uint32_t>(((old >> 18u) ^ old) >> 27u);
        const auto rotation = static_cast<std::uint32_t>(old >> 59u);
        return (xorshifted >> rotation) | (xorshifted << ((32u - rotation) & 31u));
    }
};
// ANCHOR_END: pcg32

// ANCHOR: uniform
// A float in [0,1) from 32 random bits. The product rounds up to 1 for bits
// near 2^32, so it is clamped to the largest float below 1.
inline float unit_float(std::uint32_t bits) {
    return std::min(static_cast<float>(bits) * 0x1p-32f, 0x1.fffffep-1f);
}
// A double in [0,1) from 64 random bits, likewise.
inline double unit_double(std::uint64_t bits) {
    return std::min(static_cast<double>(bits) * 0x1p-64, 0x1.fffffffffffffp-1);
}

inline float uniform_float(Pcg32& rng) { return unit_float(rng.next_u32()); }
inline double uniform_double(Pcg32& rng) {
    const std::uint64_t high = rng.next_u32();
    return unit_double((high << 32u) | rng.next_u32());
}
// ANCHOR_END: uniform

}  // namespace mc
