#include <doctest/doctest.h>

#include <cmath>
#include <vector>

#include "stats.h"

TEST_CASE("running stats match the two-pass formulas") {
    const std::vector<double> ys{2.0, 4.0, 4.0, 4.0, 5.0, 5.0, 7.0, 9.0};
    mc::RunningStats stats;
    for (const double y : ys) stats.add(y);
    CHECK(stats.count == 8);
    CHECK(stats.mean == doctest::Approx(5.0).epsilon(1e-15));
    CHECK(stats.variance() == doctest::Approx(32.0 / 7.0).epsilon(1e-14));
    CHECK(stats.standard_error() == doctest::Approx(std::sqrt(32.0 / 7.0 / 8.0)).epsilon(1e-14));
}

TEST_CASE("running stats survive a large offset") {
    // E[Y^2] - E[Y]^2 would lose every digit here; Welford's update does not.
    mc::RunningStats stats;
    for (int i = 0; i < 1000; ++i) stats.add(1e9 + (i % 2 ? 1.0 : -1.0));
    CHECK(stats.variance() == doctest::Approx(1000.0 / 999.0).epsilon(1e-9));
}

TEST_CASE("normal quantiles match the table") {
    CHECK(mc::normal_two_sided_critical(0.05) == doctest::Approx(1.959964).epsilon(1e-6));
    CHECK(mc::normal_two_sided_critical(1e-3) == doctest::Approx(3.290527).epsilon(1e-6));
    CHECK(mc::normal_two_sided_p(1.959964) == doctest::Approx(0.05).epsilon(1e-5));
}

TEST_CASE("sidak splits the family level") {
    const double a = mc::sidak_alpha(1e-3, 10);
    CHECK(1.0 - std::pow(1.0 - a, 10) == doctest::Approx(1e-3).epsilon(1e-9));
    CHECK(a > 1e-4);  // a little less strict than Bonferroni's alpha / m
    CHECK(a < 1.001e-4);
    CHECK(mc::sidak_alpha(0.05, 1) == doctest::Approx(0.05).epsilon(1e-12));
}

TEST_CASE("sample moments give the standard errors of a mean and of a variance") {
    const std::vector<double> ys{0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 8.0};
    const mc::SampleMoments m = mc::sample_moments(ys);
    CHECK(m.count == 8.0);
    CHECK(m.mean == doctest::Approx(1.0).epsilon(1e-15));
    CHECK(m.variance == doctest::Approx(8.0).epsilon(1e-15));  // (7 + 49) / 7
    CHECK(m.mu4 == doctest::Approx(301.0).epsilon(1e-15));     // (7 + 2401) / 8
    CHECK(m.standard_error() == doctest::Approx(1.0).epsilon(1e-15));
    CHECK(m.variance_standard_error() == doctest::Approx(std::sqrt((301.0 - 64.0) / 8)).epsilon(1e-15));
    // For a handful of values mu4 - s^4 can come out negative: the error is then 0, not NaN.
    const std::vector<double> few{1.0, 2.0, 3.0, 4.0};
    CHECK(mc::sample_moments(few).variance_standard_error() == 0.0);
}
