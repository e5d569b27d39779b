#pragma once
// Goodness-of-fit tests: does a sampler produce the distribution it claims?
// Each test returns a report with its statistic, degrees of freedom and
// p-value, judged against a significance level, so a failing check says why.
#include <cstdint>
#include <functional>
#include <iosfwd>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace mc {

// ANCHOR: test-report
// The outcome of one statistical test. p is the probability, if the sampler
// is right, of a statistic at least this extreme. The test rejects the
// sampler when p < alpha. A test that could not be carried out has p = NaN:
// it then neither passes nor rejects, so no check on it can succeed.
struct TestReport {
    std::string test;  // "chi-square", "Kolmogorov-Smirnov", ...
    double statistic = 0.0;
    double dof = 0.0;  // degrees of freedom, 0 where the test has none
    double p = 0.0;
    double alpha = 0.0;
    std::string note;      // sample count, cells pooled, what went wrong
    std::string map = {};  // for counts on a grid: where they miss (deviation_map)

    bool passed() const { return p >= alpha; }
    bool rejected() const { return p < alpha; }
};
std::ostream& operator<<(std::ostream& out, const TestReport& report);
// ANCHOR_END: test-report

// ANCHOR: gamma-q
// The regularized upper incomplete gamma function
// Q(a, x) = (1 / Gamma(a)) * integral_x^inf t^(a-1) e^(-t) dt.
double regularized_gamma_q(double a, double x);

// The probability that a chi-square variable with dof degrees of freedom
// exceeds x: Q(dof / 2, x / 2).
inline double chi_square_upper_tail(double x, double dof) { return regularized_gamma_q(0.5 * dof, 0.5 * x); }
// ANCHOR_END: gamma-q

// ANCHOR: chi-square
// Pearson's chi-square test of observed counts against expected counts
// (N times each cell's probability). Cells are sorted by expected count and
// those under 5 are pooled until the pool reaches 5; a sample in a cell of
// expected count 0 rejects the sampler outright. For counts on a grid, give
// its row length as `columns`, and the report carries the deviation map.
TestReport chi_square_test(std::span<const double> observed, std::span<const double> expected, double alpha,
                           int columns = 0);
// ANCHOR_END: chi-square

// ANCHOR: deviation-map
// Where the counts miss, as a picture in text: the cells in rows of `columns`,
// one character each by the cell's deviation z = (O - E) / sqrt(E):
// '.' within 2, '+' or '-' beyond 2, '#' or '=' beyond 4 (too many or too
// few), '!' for a sample where none can be (E = 0), ' ' for an empty cell of E = 0.
std::string deviation_map(std::span<const double> observed, std::span<const double> expected, int columns);
// ANCHOR_END: deviation-map

// ANCHOR: cell-masses
// Where a density has no closed-form cell masses: the probability of each of
// nx * ny equal cells of [x0,x1) x [y0,y1), cell (i, j) at index i * ny + j,
// by the midpoint rule on sub x sub points per cell.
std::vector<double> cell_masses_by_quadrature(const std::function<double(double, double)>& pdf, double x0,
                                              double x1, int nx, double y0, double y1, int ny, int sub);

// Masses t that are off from the true p shift the mean of Pearson's statistic
// for N samples by about N sum (t - p)^2 / t. Estimated from a finer
// quadrature standing in for p, it must stay far below the statistic's
// standard deviation, sqrt(2 K) for K cells.
double quadrature_shift(std::span<const double> masses, std::span<const double> finer, double n);
// ANCHOR_END: cell-masses

// ANCHOR: kolmogorov-smirnov
// Q_KS(lambda) = 2 sum_{j>=1} (-1)^(j-1) exp(-2 j^2 lambda^2): the limiting
// probability that sqrt(N) times the KS distance exceeds lambda.
double kolmogorov_q(double lambda);

// The one-sample Kolmogorov-Smirnov test of samples against a continuous CDF.
TestReport kolmogorov_smirnov_test(std::vector<double> samples, const std::function<double(double)>& cdf,
                                   double alpha);

// The two-sample test: do two sets of samples come from the same law?
TestReport kolmogorov_smirnov_two_sample_test(std::vector<double> a, std::vector<double> b, double alpha);
// ANCHOR_END: kolmogorov-smirnov

// ANCHOR: binomial-test
// Is a count of successes in n trials consistent with the rate p? The normal
// approximation to the binomial, z = (k - n p) / sqrt(n p (1 - p)), two-sided.
TestReport binomial_test(std::int64_t successes, std::int64_t trials, double p, double alpha);
// ANCHOR_END: binomial-test

// ANCHOR: z-test
// Is a measured mean or variance consistent with the value expected of it?
// z = (measured - expected) / se, two-sided against the normal law, which a
// mean or variance of many independent values follows closely. `what` names
// the quantity in the report ("mean", "variance", "slope").
TestReport z_test(std::string_view what, double measured, double expected, double se, double alpha);
// Many such z's at once: if each is standard normal and they are
// independent, the sum of their squares is chi-square with `terms` degrees of
// freedom, and too large a sum rejects them together.
inline TestReport z_squared_sum_test(double sum_z2, int terms, double alpha) {
    return {"chi-square", sum_z2, double(terms), chi_square_upper_tail(sum_z2, terms), alpha, "sum of z^2"};
}
// ANCHOR_END: z-test

}  // namespace mc
