#pragma once
// Samplers, each as a family: sample_x(u...) turns uniform numbers in [0,1)
// into a sample, x_pdf(...) is its density, and invert_x(...) maps a sample
// back to the uniform number that produced it, where that inverse exists.
#include <algorithm>
#include <cmath>
#include <numbers>
#include <span>
#include <vector>

#include <glm/geometric.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "rng.h"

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

// ANCHOR: discrete
// A discrete distribution over events 0..K-1, held as its CDF
// P_j = p_0 + ... + p_j. The weights need not sum to 1; the last entry is
// set to exactly 1 so that every u in [0,1) falls in some event.
inline std::vector<double> discrete_cdf(std::span<const double> weights) {
    std::vector<double> cdf(weights.size());
    double sum = 0.0;
    for (std::size_t j = 0; j < weights.size(); ++j) cdf[j] = sum += weights[j];
    for (double& c : cdf) c /= sum;
    if (!cdf.empty()) cdf.back() = 1.0;
    return cdf;
}
inline double discrete_pmf(std::span<const double> cdf, int j) { return cdf[j] - (j > 0 ? cdf[j - 1] : 0.0); }

// The event j with P_(j-1) <= u < P_j, by walking the CDF: up to K steps.
inline int sample_discrete_linear(std::span<const double> cdf, double u) {
    int j = 0;
    while (j + 1 < static_cast<int>(cdf.size()) && u >= cdf[j]) ++j;
    return j;
}

// The same event by binary search, in about log2 K steps.
inline int sample_discrete(std::span<const double> cdf, double u) {
    const auto above = std::upper_bound(cdf.begin(), cdf.end(), u);  // first P_j > u
    return std::min(static_cast<int>(above - cdf.begin()), static_cast<int>(cdf.size()) - 1);
}

// Where u fell inside its event's interval [P_(j-1), P_j), rescaled to [0,1):
// again a uniform number, independent of the event, ready for reuse.
inline double remap_discrete(std::span<const double> cdf, int j, double u) {
    const double below = j > 0 ? cdf[j - 1] : 0.0;
    return std::min((u - below) / (cdf[j] - below), 0x1.fffffffffffffp-1);
}
// ANCHOR_END: discrete

// ANCHOR: power
// The power density p(x) = (n+1) x^n on [0,1), the normalised x^n.
// Its CDF is P(x) = x^(n+1), so inverting P gives x = u^(1/(n+1)).
inline double sample_power(int n, double u) { return std::pow(u, 1.0 / (n + 1)); }
inline double power_pdf(int n, double x) { return x >= 0.0 && x < 1.0 ? (n + 1) * std::pow(x, n) : 0.0; }
inline double invert_power(int n, double x) { return std::pow(x, n + 1); }
// ANCHOR_END: power

// ANCHOR: power-max
// The max of k uniforms is below x exactly when all k are: its CDF is x^k.
// So the max of n+1 uniforms has the density (n+1) x^n of sample_power(n, .).
inline double sample_power_max(std::span<const double> u) { return *std::max_element(u.begin(), u.end()); }
// ANCHOR_END: power-max

// ANCHOR: disk-polar
// The unit disk, uniformly: p = 1/pi inside. The area inside radius r is a
// fraction r^2 of the whole, so r = sqrt(u2); the angle is uniform.
inline glm::dvec2 sample_disk_polar(double u1, double u2) {
    const double phi = 2.0 * std::numbers::pi * u1, r = std::sqrt(u2);
    return {r * std::cos(phi), r * std::sin(phi)};
}
inline double disk_pdf(glm::dvec2 p) { return glm::dot(p, p) < 1.0 ? std::numbers::inv_pi : 0.0; }
inline glm::dvec2 invert_disk_polar(glm::dvec2 p) {
    double phi = std::atan2(p.y, p.x);
    if (phi < 0.0) phi += 2.0 * std::numbers::pi;
    return {phi / (2.0 * std::numbers::pi), glm::dot(p, p)};
}
// ANCHOR_END: disk-polar

// ANCHOR: disk-concentric
// Shirley and Chiu's concentric map: squares around the centre of [-1,1]^2
// go to circles around the centre of the disk, with area kept in proportion,
// so neighbouring (u1, u2) stay neighbours and strata keep their shape.
inline glm::dvec2 sample_disk_concentric(double u1, double u2) {
    const double a = 2.0 * u1 - 1.0, b = 2.0 * u2 - 1.0;
    if (a == 0.0 && b == 0.0) return {0.0, 0.0};
    constexpr double quarter_pi = 0.25 * std::numbers::pi;
    const bool wide = std::abs(a) > std::abs(b);  // the left and right quarters of the square
    const double r = wide ? a : b;
    const double phi = wide ? quarter_pi * (b / a) : 2.0 * quarter_pi - quarter_pi * (a / b);
    return {r * std::cos(phi), r * std::sin(phi)};
}
inline glm::dvec2 invert_disk_concentric(glm::dvec2 p) {
    const double r = glm::length(p);
    if (r == 0.0) return {0.5, 0.5};
    double a, b;
    if (std::abs(p.x) >= std::abs(p.y)) {
        a = std::copysign(r, p.x);
        b = a * std::atan(p.y / p.x) * 4.0 * std::numbers::inv_pi;
    } else {
        b = std::copysign(r, p.y);
        a = b * std::atan(p.x / p.y) * 4.0 * std::numbers::inv_pi;
    }
    return {0.5 * (a + 1.0), 0.5 * (b + 1.0)};
}
// ANCHOR_END: disk-concentric

// ANCHOR: rejection
// A rejection sampler's result: the accepted value, and how many candidates
// were drawn to find it (the acceptance rate is 1 / its mean).
template <class T>
struct Accepted {
    T value;
    int candidates;
};

// The unit disk by rejection from its square [-1,1)^2: accept a candidate
// inside the circle. The acceptance rate is pi/4.
inline Accepted<glm::dvec2> sample_disk_rejection(Pcg32& rng) {
    for (int k = 1;; ++k) {
        const glm::dvec2 p{2.0 * uniform_double(rng) - 1.0, 2.0 * uniform_double(rng) - 1.0};
        if (glm::dot(p, p) < 1.0) return {p, k};
    }
}

// A uniform direction on the unit sphere: a point uniform in the ball, by
// rejection from its cube [-1,1)^3 (acceptance rate pi/6), pushed out to the
// sphere. The ball looks the same in every direction, so the direction is
// uniform. The centre itself has no direction and is rejected too.
inline Accepted<glm::dvec3> sample_sphere_rejection(Pcg32& rng) {
    for (int k = 1;; ++k) {
        const glm::dvec3 p{2.0 * uniform_double(rng) - 1.0, 2.0 * uniform_double(rng) - 1.0,
                           2.0 * uniform_double(rng) - 1.0};
        const double r2 = glm::dot(p, p);
        if (r2 < 1.0 && r2 > 0.0) return {p / std::sqrt(r2), k};
    }
}
// The density of a uniform direction, per unit solid angle.
inline double uniform_sphere_pdf() { return 0.25 * std::numbers::inv_pi; }
// ANCHOR_END: rejection

// ANCHOR: hemisphere
// Directions on the hemisphere about +z (a local frame: z is the surface
// normal). Densities are per unit solid angle, and 0 below the surface.
//
// Uniform: z = cos(theta) is uniform on [0, 1), the same Archimedes argument
// as for the sphere, so p(w) = 1 / (2 pi).
inline glm::dvec3 sample_hemisphere_uniform(double u1, double u2) {
    const double z = u1, r = std::sqrt(std::max(0.0, 1.0 - z * z));
    const double phi = 2.0 * std::numbers::pi * u2;
    return {r * std::cos(phi), r * std::sin(phi), z};
}
inline double uniform_hemisphere_pdf(const glm::dvec3& w) {
    return w.z > 0.0 ? 0.5 * std::numbers::inv_pi : 0.0;
}

// Cosine-weighted: a uniform point on the unit disk lifted straight up to the
// hemisphere (Malley's method). The disk's density 1/pi per unit area becomes
// cos(theta)/pi per unit solid angle, since dA = cos(theta) dw.
inline glm::dvec3 sample_hemisphere_cosine(double u1, double u2) {
    const glm::dvec2 p = sample_disk_concentric(u1, u2);
    return {p.x, p.y, std::sqrt(std::max(0.0, 1.0 - glm::dot(p, p)))};
}
inline double cosine_hemisphere_pdf(const glm::dvec3& w) {
    return w.z > 0.0 ? w.z * std::numbers::inv_pi : 0.0;
}

// A right-handed orthonormal frame (t, b, n) about a unit normal n, without
// branches on its direction (Duff et al. 2017), to carry local directions
// to the world: to_world(frame, {0, 0, 1}) is n.
struct Frame {
    glm::dvec3 t, b, n;
};
inline Frame frame_about(const glm::dvec3& n) {
    const double sign = std::copysign(1.0, n.z);
    const double a = -1.0 / (sign + n.z), c = n.x * n.y * a;
    return {{1.0 + sign * n.x * n.x * a, sign * c, -sign * n.x}, {c, sign + n.y * n.y * a, -n.y}, n};
}
inline glm::dvec3 to_world(const Frame& f, const glm::dvec3& local) {
    return local.x * f.t + local.y * f.b + local.z * f.n;
}
inline glm::dvec3 to_local(const Frame& f, const glm::dvec3& w) {
    return {glm::dot(w, f.t), glm::dot(w, f.b), glm::dot(w, f.n)};
}
// ANCHOR_END: hemisphere

}  // namespace mc
