#pragma once
// Samplers, each as a family: sample_x(u...) turns uniform numbers in [0,1)
// into a sample, x_pdf(...) is its density, and invert_x(...) maps a sample
// back to the uniform number that produced it, where that inverse exists.
#include <cmath>
#include <numbers>

namespace mc {

// ANCHOR: uniform-interval
// The uniform density on [a, b): p(x) = 1 / (b - a).
inline double sample_uniform_interval(double a, double b, double u) { return a + (b - a) * u; }
inline double uniform_interval_pdf(double a, double b, double x) {
    return x >= a && x < b ? 1.0 / (b - a) : 0.0;
}
inline double invert_uniform_interval(double a, double b, double x) { return (x - a) / (b - a); }
// ANCHOR_END: uniform-interval

// ANCHOR: cos-density
// The density p(x) = cos x on [0, pi/2). Its CDF is sin x, so x = asin(u).
inline double sample_cos(double u) { return std::asin(u); }
inline double cos_pdf(double x) { return x >= 0.0 && x < 0.5 * std::numbers::pi ? std::cos(x) : 0.0; }
inline double invert_cos(double x) { return std::sin(x); }
// ANCHOR_END: cos-density

}  // namespace mc
