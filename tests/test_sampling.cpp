#include <doctest/doctest.h>

#include <cmath>
#include <numbers>

#include "sampling.h"

TEST_CASE("uniform interval family round trips and has its pdf") {
    for (double u = 0.0; u < 1.0; u += 0.0625) {
        const double x = mc::sample_uniform_interval(5, 7, u);
        CHECK(mc::invert_uniform_interval(5, 7, x) == doctest::Approx(u));
        CHECK(mc::uniform_interval_pdf(5, 7, x) == 0.5);
    }
    CHECK(mc::uniform_interval_pdf(5, 7, 7.0) == 0.0);
    CHECK(mc::uniform_interval_pdf(5, 7, 4.999) == 0.0);
}

TEST_CASE("cos family round trips and its pdf is the derivative of its cdf") {
    for (double u = 0.0; u < 1.0; u += 0.0625) {
        const double x = mc::sample_cos(u);
        CHECK(mc::invert_cos(x) == doctest::Approx(u).epsilon(1e-12));
        const double h = 1e-6;
        const double slope = (mc::invert_cos(x + h) - mc::invert_cos(x - h)) / (2 * h);
        if (x > h) CHECK(mc::cos_pdf(x) == doctest::Approx(slope).epsilon(1e-6));
    }
    CHECK(mc::cos_pdf(-1e-9) == 0.0);
    CHECK(mc::cos_pdf(std::numbers::pi / 2) == 0.0);
}
