#pragma once
// Statistics the chapters measure with: the running mean and variance of a
// stream of samples (Welford 1962), standard errors, and the normal quantiles
// that turn a significance level into a tolerance.
#include <cmath>
#include <cstdint>

namespace mc {

// ANCHOR: running-stats
// Mean and variance in one pass, without the cancellation of E[Y^2] - E[Y]^2.
struct RunningStats {
    std::int64_t count = 0;
    double mean = 0.0;
    double m2 = 0.0;  // sum of squared deviations from the current mean

    void add(double y) {
        ++count;
        const double delta = y - mean;
        mean += delta / static_cast<double>(count);
        m2 += delta * (y - mean);
    }
    // The unbiased sample variance, with N - 1 in the denominator.
    double variance() const { return count > 1 ? m2 / static_cast<double>(count - 1) : 0.0; }
    // The standard error of the mean: sigma / sqrt(N).
    double standard_error() const { return std::sqrt(variance() / static_cast<double>(count)); }
};
// ANCHOR_END: running-stats

// The probability that a standard normal variable exceeds |z| in either
// direction: 2 (1 - Phi(|z|)).
inline double normal_two_sided_p(double z) { return std::erfc(std::abs(z) / std::sqrt(2.0)); }

// The z with normal_two_sided_p(z) = alpha, by bisection (alpha in (0, 1)).
inline double normal_two_sided_critical(double alpha) {
    double lo = 0.0, hi = 40.0;
    for (int i = 0; i < 200; ++i) {
        const double mid = 0.5 * (lo + hi);
        (normal_two_sided_p(mid) > alpha ? lo : hi) = mid;
    }
    return 0.5 * (lo + hi);
}

// Sidak's correction: the level each of m independent tests must meet so that
// the family of m tests has overall false-alarm probability alpha.
inline double sidak_alpha(double alpha, int m) { return -std::expm1(std::log1p(-alpha) / m); }

// The family significance level of every statistical test in the book.
inline constexpr double family_alpha = 1e-3;

}  // namespace mc
