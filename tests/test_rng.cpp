#include <doctest/doctest.h>

#include <algorithm>
#include <cstdint>
#include <vector>

#include "rng.h"
#include "stats.h"

TEST_CASE("pcg32 matches the published reference stream") {
    // pcg32-demo from the PCG reference implementation: seed 42, stream 54.
    mc::Pcg32 rng(42u, 54u);
    const std::vector<std::uint32_t> expected{0xa15c02b7, 0x7b47f409, 0xba1d3330,
                                              0x83d2f293, 0xbfa4784b, 0xcbed606e};
    for (const std::uint32_t value : expected) CHECK(rng.next_u32() == value);
}

TEST_CASE("pcg32 streams with the same seed differ") {
    mc::Pcg32 a(7u, 1u), b(7u, 2u);
    int same = 0;
    for (int i = 0; i < 1000; ++i) same += a.next_u32() == b.next_u32();
    CHECK(same <= 2);
}

TEST_CASE("uniform floats stay in the half-open unit interval") {
    mc::Pcg32 rng(1u, 1u);
    float lo = 1.0f, hi = 0.0f;
    for (int i = 0; i < 100000; ++i) {
        const float u = mc::uniform_float(rng);
        lo = std::min(lo, u);
        hi = std::max(hi, u);
    }
    CHECK(lo >= 0.0f);
    CHECK(hi < 1.0f);
    CHECK(lo < 1e-4f);
    CHECK(hi > 1.0f - 1e-4f);
}

TEST_CASE("the largest bit patterns map below 1") {
    // Without the clamp both products would round to exactly 1.
    CHECK(static_cast<float>(0xffffffffu) * 0x1p-32f == 1.0f);
    CHECK(mc::unit_float(0xffffffffu) < 1.0f);
    CHECK(mc::unit_double(0xffffffffffffffffULL) < 1.0);
    CHECK(mc::unit_float(0u) == 0.0f);
    CHECK(mc::unit_double(0u) == 0.0);
    CHECK(mc::unit_float(0x80000000u) == 0.5f);
}

TEST_CASE("uniform doubles have mean one half and variance one twelfth") {
    mc::Pcg32 rng(3u, 9u);
    mc::RunningStats stats;
    const int n = 200000;
    double lo = 1.0, hi = 0.0;
    for (int i = 0; i < n; ++i) {
        const double u = mc::uniform_double(rng);
        lo = std::min(lo, u);
        hi = std::max(hi, u);
        stats.add(u);
    }
    CHECK(lo >= 0.0);
    CHECK(hi < 1.0);
    // Tolerances from the standard errors at the family level split over 2 tests.
    const double z = mc::normal_two_sided_critical(mc::sidak_alpha(mc::family_alpha, 2));
    const double se_mean = std::sqrt(1.0 / 12.0 / n);
    const double se_var = std::sqrt((1.0 / 80.0 - 1.0 / 144.0) / n);  // sqrt((mu4 - sigma^4)/N)
    CHECK(std::abs(stats.mean - 0.5) <= z * se_mean);
    CHECK(std::abs(stats.variance() - 1.0 / 12.0) <= z * se_var);
}
