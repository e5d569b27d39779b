#include "goodness_of_fit.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <numeric>
#include <ostream>
#include <sstream>

namespace mc {

namespace {

constexpr double nan = std::numeric_limits<double>::quiet_NaN();

TestReport invalid(std::string test, double alpha, std::string why) {
    return {std::move(test), nan, 0.0, nan, alpha, std::move(why)};
}

}  // namespace

std::ostream& operator<<(std::ostream& out, const TestReport& r) {
    const auto flags = out.flags();
    const auto precision = out.precision(4);
    out << r.test << ": statistic " << r.statistic;
    if (r.dof > 0) out << ", dof " << r.dof;
    out << ", p = " << r.p << ", alpha " << r.alpha << ": "
        << (r.passed()     ? "passes"
            : r.rejected() ? "rejected"
                           : "not carried out");
    if (!r.note.empty()) out << " (" << r.note << ")";
    if (!r.map.empty()) out << "\n" << r.map;
    out.flags(flags);
    out.precision(precision);
    return out;
}

// ANCHOR: gamma-q-impl
double regularized_gamma_q(double a, double x) {
    if (!(a > 0.0) || std::isnan(x)) return nan;
    if (x <= 0.0) return 1.0;
    if (std::isinf(x)) return 0.0;
    constexpr double eps = 1e-15;
    constexpr int max_iterations = 100000;
    // x^a e^(-x) / Gamma(a), in logarithms so that large a and x do not overflow.
    const double log_prefactor = a * std::log(x) - x - std::lgamma(a);
    if (x < a + 1.0) {
        // Series for P = 1 - Q: P = x^a e^(-x) / Gamma(a+1) * sum_n x^n / ((a+1)...(a+n)).
        double term = 1.0 / a, sum = term;
        for (int n = 1; n < max_iterations; ++n) {
            term *= x / (a + n);
            sum += term;
            if (std::abs(term) < std::abs(sum) * eps) return 1.0 - sum * std::exp(log_prefactor);
        }
        return nan;
    }
    // Continued fraction for Q, evaluated by the modified Lentz method.
    constexpr double tiny = 1e-300;
    double b = x + 1.0 - a, c = 1.0 / tiny, d = 1.0 / b, h = d;
    for (int i = 1; i < max_iterations; ++i) {
        const double an = -i * (i - a);
        b += 2.0;
        d = an * d + b;
        if (std::abs(d) < tiny) d = tiny;
        c = b + an / c;
        if (std::abs(c) < tiny) c = tiny;
        d = 1.0 / d;
        const double delta = d * c;
        h *= delta;
        if (std::abs(delta - 1.0) < eps) return std::exp(log_prefactor) * h;
    }
    return nan;
}
// ANCHOR_END: gamma-q-impl

// ANCHOR: chi-square-impl
namespace {

// Pearson's statistic and its p-value, without the map.
TestReport pearson_test(std::span<const double> observed, std::span<const double> expected, double alpha) {
    const std::string name = "chi-square";
    constexpr double min_expected = 5.0;
    if (observed.size() != expected.size())
        return invalid(name, alpha, "observed and expected differ in size");
    std::vector<std::size_t> order;
    double impossible = 0.0, total = 0.0;
    for (std::size_t i = 0; i < expected.size(); ++i) {
        if (!(expected[i] >= 0.0) || !std::isfinite(expected[i]) || !(observed[i] >= 0.0))
            return invalid(name, alpha, "a count is negative or not finite");
        total += observed[i];
        if (expected[i] > 0.0)
            order.push_back(i);
        else
            impossible += observed[i];
    }
    if (impossible > 0.0) {
        std::ostringstream why;
        why << impossible << " samples in cells of expected count 0";
        return {name, std::numeric_limits<double>::infinity(), 0.0, 0.0, alpha, why.str()};
    }
    std::stable_sort(order.begin(), order.end(),
                     [&](std::size_t i, std::size_t j) { return expected[i] < expected[j]; });
    // Smallest cells first: pool them until the pool's expected count reaches
    // 5. A pool still short at the end joins the last term.
    struct Term {
        double observed = 0.0, expected = 0.0;
    };
    std::vector<Term> terms;
    Term pool;
    int pooled = 0;
    for (const std::size_t i : order) {
        if (pool.expected > 0.0 || expected[i] < min_expected) {
            pool.observed += observed[i];
            pool.expected += expected[i];
            ++pooled;
            if (pool.expected < min_expected) continue;
            terms.push_back(pool);
            pool = {};
        } else {
            terms.push_back({observed[i], expected[i]});
        }
    }
    if (pool.expected > 0.0 && !terms.empty()) {
        terms.back().observed += pool.observed;
        terms.back().expected += pool.expected;
    }
    std::ostringstream note;
    note << "N = " << total << ", " << terms.size() << " terms from " << order.size() << " cells, " << pooled
         << " pooled";
    if (terms.size() < 2) return invalid(name, alpha, "fewer than 2 terms: " + note.str());
    double statistic = 0.0;
    for (const Term& t : terms)
        statistic += (t.observed - t.expected) * (t.observed - t.expected) / t.expected;
    const double dof = static_cast<double>(terms.size() - 1);
    return {name, statistic, dof, chi_square_upper_tail(statistic, dof), alpha, note.str()};
}

}  // namespace

TestReport chi_square_test(std::span<const double> observed, std::span<const double> expected, double alpha,
                           int columns) {
    TestReport report = pearson_test(observed, expected, alpha);
    if (columns > 0 && observed.size() == expected.size())
        report.map = deviation_map(observed, expected, columns);
    return report;
}
// ANCHOR_END: chi-square-impl

std::string deviation_map(std::span<const double> observed, std::span<const double> expected, int columns) {
    if (observed.size() != expected.size() || columns < 1) return "(no map: sizes differ)";
    std::string map;
    for (std::size_t i = 0; i < observed.size(); ++i) {
        const double o = observed[i], e = expected[i];
        const double z = e > 0.0 ? (o - e) / std::sqrt(e) : 0.0;
        map += e <= 0.0    ? (o > 0.0 ? '!' : ' ')
               : z >= 4.0  ? '#'
               : z >= 2.0  ? '+'
               : z <= -4.0 ? '='
               : z <= -2.0 ? '-'
                           : '.';
        if ((i + 1) % columns == 0 || i + 1 == observed.size()) map += '\n';
    }
    return map;
}

std::vector<double> cell_masses_by_quadrature(const std::function<double(double, double)>& pdf, double x0,
                                              double x1, int nx, double y0, double y1, int ny, int sub) {
    std::vector<double> masses(static_cast<std::size_t>(nx) * ny, 0.0);
    const double hx = (x1 - x0) / (nx * sub), hy = (y1 - y0) / (ny * sub);
    for (int i = 0; i < nx * sub; ++i)
        for (int j = 0; j < ny * sub; ++j)
            masses[(i / sub) * ny + j / sub] += pdf(x0 + (i + 0.5) * hx, y0 + (j + 0.5) * hy) * hx * hy;
    return masses;
}

double quadrature_shift(std::span<const double> masses, std::span<const double> finer, double n) {
    if (masses.size() != finer.size()) return nan;
    double shift = 0.0;
    for (std::size_t i = 0; i < masses.size(); ++i)
        if (masses[i] > 0.0) shift += (masses[i] - finer[i]) * (masses[i] - finer[i]) / masses[i];
    return n * shift;
}

// ANCHOR: kolmogorov-smirnov-impl
double kolmogorov_q(double lambda) {
    if (std::isnan(lambda)) return nan;
    if (lambda <= 0.0) return 1.0;
    constexpr double pi = std::numbers::pi;
    if (lambda < 1.18) {
        // For small lambda the alternating series converges slowly; this
        // equivalent (Jacobi theta) form converges fast:
        // Q = 1 - sqrt(2 pi) / lambda * sum_j exp(-(2j-1)^2 pi^2 / (8 lambda^2)).
        double sum = 0.0;
        for (int j = 1; j < 100; ++j) {
            const double term = std::exp(-(2 * j - 1) * (2 * j - 1) * pi * pi / (8 * lambda * lambda));
            sum += term;
            if (term < 1e-17 * sum) break;
        }
        return 1.0 - std::sqrt(2 * pi) / lambda * sum;
    }
    double sum = 0.0, sign = 1.0;
    for (int j = 1; j < 100; ++j) {
        const double term = std::exp(-2.0 * j * j * lambda * lambda);
        sum += sign * term;
        sign = -sign;
        if (term < 1e-17 * std::abs(sum)) break;
    }
    return std::clamp(2.0 * sum, 0.0, 1.0);
}

namespace {

// The asymptotic p-value of a KS distance D with effective sample count n,
// with Stephens' correction for finite n.
double kolmogorov_p(double distance, double n) {
    const double root = std::sqrt(n);
    return kolmogorov_q((root + 0.12 + 0.11 / root) * distance);
}

}  // namespace

TestReport kolmogorov_smirnov_test(std::vector<double> samples, const std::function<double(double)>& cdf,
                                   double alpha) {
    const std::string name = "Kolmogorov-Smirnov";
    if (samples.empty()) return invalid(name, alpha, "no samples");
    std::sort(samples.begin(), samples.end());
    const double n = static_cast<double>(samples.size());
    double distance = 0.0;
    for (std::size_t i = 0; i < samples.size(); ++i) {
        const double f = cdf(samples[i]);
        if (!(f >= 0.0 && f <= 1.0)) return invalid(name, alpha, "the CDF left [0, 1] at a sample");
        distance = std::max({distance, f - i / n, (i + 1) / n - f});
    }
    std::ostringstream note;
    note << "N = " << samples.size();
    return {name, distance, 0.0, kolmogorov_p(distance, n), alpha, note.str()};
}

TestReport kolmogorov_smirnov_two_sample_test(std::vector<double> a, std::vector<double> b, double alpha) {
    const std::string name = "two-sample Kolmogorov-Smirnov";
    if (a.empty() || b.empty()) return invalid(name, alpha, "no samples");
    std::sort(a.begin(), a.end());
    std::sort(b.begin(), b.end());
    const double na = static_cast<double>(a.size()), nb = static_cast<double>(b.size());
    // Walk both sorted lists together; ties advance both empirical CDFs at once.
    double distance = 0.0;
    std::size_t i = 0, j = 0;
    while (i < a.size() && j < b.size()) {
        const double x = std::min(a[i], b[j]);
        while (i < a.size() && a[i] <= x) ++i;
        while (j < b.size() && b[j] <= x) ++j;
        distance = std::max(distance, std::abs(i / na - j / nb));
    }
    std::ostringstream note;
    note << "N = " << a.size() << " and " << b.size();
    return {name, distance, 0.0, kolmogorov_p(distance, na * nb / (na + nb)), alpha, note.str()};
}
// ANCHOR_END: kolmogorov-smirnov-impl

// ANCHOR: binomial-test-impl
TestReport binomial_test(std::int64_t successes, std::int64_t trials, double p, double alpha) {
    const std::string name = "binomial z";
    if (trials <= 0 || successes < 0 || successes > trials || !(p >= 0.0 && p <= 1.0))
        return invalid(name, alpha, "needs 0 <= successes <= trials, trials > 0 and 0 <= p <= 1");
    const double n = static_cast<double>(trials), k = static_cast<double>(successes);
    std::ostringstream note;
    note << successes << " of " << trials << ", rate " << k / n << " against " << p;
    const double sd = std::sqrt(n * p * (1.0 - p));
    if (sd == 0.0) {  // p is 0 or 1: only k = n p is possible
        const double z = k == n * p ? 0.0 : std::numeric_limits<double>::infinity();
        return {name, z, 0.0, z == 0.0 ? 1.0 : 0.0, alpha, note.str()};
    }
    const double z = (k - n * p) / sd;
    return {name, z, 0.0, std::erfc(std::abs(z) / std::sqrt(2.0)), alpha, note.str()};
}
// ANCHOR_END: binomial-test-impl

// ANCHOR: z-test-impl
TestReport z_test(std::string_view what, double measured, double expected, double se, double alpha) {
    const std::string name = "z-test of the " + std::string(what);
    if (!(se > 0.0) || !std::isfinite(se) || !std::isfinite(measured) || !std::isfinite(expected))
        return invalid(name, alpha, "needs a finite measurement and expectation and a standard error > 0");
    std::ostringstream note;
    note.precision(6);
    note << "measured " << measured << ", expected " << expected << ", se " << se;
    const double z = (measured - expected) / se;
    return {name, z, 0.0, std::erfc(std::abs(z) / std::sqrt(2.0)), alpha, note.str()};
}
// ANCHOR_END: z-test-impl

}  // namespace mc
