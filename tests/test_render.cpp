#include <doctest/doctest.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <stdexcept>
#include <vector>

#include "direct_lighting.h"
#include "render.h"
#include "scene.h"
#include "stats.h"

using mc::dvec3;

namespace {

// A tilted 0.6 x 0.9 rectangle and a point that sees it obliquely, so that no
// factor of the area-to-solid-angle conversion is 1.
const mc::Rectangle tilted{dvec3(0.2, -0.3, 1.1), dvec3(0.6, 0.0, 0.0), dvec3(0.0, 0.9 * 0.6, 0.9 * 0.8)};
const dvec3 viewer(-0.7, 0.4, -0.2);

struct Integral {
    double value = 0.0;
    double error_bound = 0.0;  // max density times the solid angle of the cells an edge crosses
};

// The integral of a density over all directions at x, by the midpoint rule on
// n x n cells equal in solid angle: z = cos(theta) in [z0, 1] about the axis
// towards the rectangle's centre, and phi in [0, 2 pi). Directions outside
// the cap z >= z0 miss the rectangle.
template <class Density>
Integral integrate_over_directions(Density density, const mc::Rectangle& rect, const dvec3& x, int n) {
    const dvec3 axis = glm::normalize(rect.point(0.5, 0.5) - x);
    const dvec3 t1 =
        glm::normalize(glm::cross(axis, std::abs(axis.x) < 0.9 ? dvec3(1, 0, 0) : dvec3(0, 1, 0)));
    const dvec3 t2 = glm::cross(axis, t1);
    double z0 = 1.0;  // the cap that holds the rectangle: its corners are the farthest from the axis
    for (int i = 0; i < 4; ++i)
        z0 = std::min(z0, glm::dot(axis, glm::normalize(rect.point(i % 2, i / 2) - x)));
    z0 -= 0.01;
    auto direction = [&](double z, double phi) {
        const double s = std::sqrt(std::max(0.0, 1.0 - z * z));
        return s * std::cos(phi) * t1 + s * std::sin(phi) * t2 + z * axis;
    };
    const double dz = (1.0 - z0) / n, dphi = 2.0 * std::numbers::pi / n;
    Integral integral;
    double max_density = 0.0;
    int edge_cells = 0;
    for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j) {
            const double p = density(direction(z0 + (i + 0.5) * dz, (j + 0.5) * dphi));
            integral.value += p * dz * dphi;
            max_density = std::max(max_density, p);
            const bool inside = p > 0.0;
            bool straddles = false;
            for (int c = 0; c < 4; ++c)
                straddles |= (density(direction(z0 + (i + c % 2) * dz, (j + c / 2) * dphi)) > 0.0) != inside;
            edge_cells += straddles;
        }
    integral.error_bound = (edge_cells + 4) * max_density * dz * dphi;  // + 4: a corner inside a cell
    return integral;
}

}  // namespace

TEST_CASE("the solid-angle density of a point sampled by area integrates to 1") {
    const auto right = [&](const dvec3& w) { return mc::rectangle_solid_angle_pdf(tilted, viewer, w); };
    const Integral i = integrate_over_directions(right, tilted, viewer, 600);
    CHECK(std::abs(i.value - 1.0) <= i.error_bound);
    CHECK(i.error_bound <= 0.05);  // a certified 5%; the actual error is about 1e-5
    // Without the cosine at the light the conversion is wrong (here by 36%),
    // and the same quadrature sees it.
    const auto wrong = [&](const dvec3& w) {
        const auto t = mc::intersect({viewer, w}, tilted, 0.0, INFINITY);
        return t ? mc::rectangle_pdf(tilted) * *t * *t : 0.0;
    };
    const Integral j = integrate_over_directions(wrong, tilted, viewer, 600);
    CHECK(std::abs(j.value - 1.0) > 10.0 * j.error_bound);
}

TEST_CASE("a sampled point's solid-angle density is the density of its direction") {
    mc::Pcg32 rng(2024, 1);
    for (int k = 0; k < 100; ++k) {
        const double u1 = mc::uniform_double(rng), u2 = mc::uniform_double(rng);
        const dvec3 y = mc::sample_rectangle(tilted, u1, u2);
        const double from_area =
            mc::area_to_solid_angle_pdf(mc::rectangle_pdf(tilted), viewer, y, tilted.normal());
        const double from_direction =
            mc::rectangle_solid_angle_pdf(tilted, viewer, glm::normalize(y - viewer));
        CHECK(from_direction == doctest::Approx(from_area).epsilon(1e-12));
    }
    CHECK(mc::rectangle_solid_angle_pdf(tilted, viewer, dvec3(0, 0, -1)) == 0.0);
}

TEST_CASE("polygon solid angles match the closed forms") {
    // A centred a x b rectangle at distance d: 4 atan(ab / (2d sqrt(4d^2 + a^2 + b^2))).
    const double a = 1.0, b = 0.5, d = 0.8;
    const std::array<dvec3, 4> r{dvec3(-a / 2, -b / 2, d), dvec3(a / 2, -b / 2, d), dvec3(a / 2, b / 2, d),
                                 dvec3(-a / 2, b / 2, d)};
    const double exact = 4.0 * std::atan(a * b / (2.0 * d * std::sqrt(4 * d * d + a * a + b * b)));
    CHECK(mc::polygon_solid_angle(r, dvec3(0.0)) == doctest::Approx(exact).epsilon(1e-13));
    // Seen from just below, a huge square covers nearly the whole upper hemisphere.
    const double s = 1e6;
    const std::array<dvec3, 4> huge{dvec3(-s, -s, 1), dvec3(s, -s, 1), dvec3(s, s, 1), dvec3(-s, s, 1)};
    CHECK(mc::polygon_solid_angle(huge, dvec3(0.0)) == doctest::Approx(2.0 * std::numbers::pi).epsilon(1e-5));
}

TEST_CASE("the mean of 1 over the solid-angle density is the solid angle") {
    // E[1/p_w] = integral over the rectangle's directions of dw: the estimator
    // of chapter 6 with f = 1, checked within its standard error.
    const std::array<dvec3, 4> corners{tilted.point(0, 0), tilted.point(1, 0), tilted.point(1, 1),
                                       tilted.point(0, 1)};
    const double omega = mc::polygon_solid_angle(corners, viewer);
    mc::Pcg32 rng(2024, 2);
    mc::RunningStats stats;
    for (int k = 0; k < 100000; ++k) {
        const double u1 = mc::uniform_double(rng), u2 = mc::uniform_double(rng);
        const dvec3 y = mc::sample_rectangle(tilted, u1, u2);
        stats.add(1.0 / mc::area_to_solid_angle_pdf(mc::rectangle_pdf(tilted), viewer, y, tilted.normal()));
    }
    const double z = mc::normal_two_sided_critical(mc::sidak_alpha(mc::family_alpha, 2));
    CHECK(std::abs(stats.mean - omega) <= z * stats.standard_error());
    // The solid angle of the whole rectangle would be missed by a sampler
    // that forgot the cosine at the light, by far more than the same tolerance.
    mc::RunningStats wrong;
    for (int k = 0; k < 100000; ++k) {
        const double u1 = mc::uniform_double(rng), u2 = mc::uniform_double(rng);
        const dvec3 d = mc::sample_rectangle(tilted, u1, u2) - viewer;
        wrong.add(tilted.area() / glm::dot(d, d));
    }
    CHECK(std::abs(wrong.mean - omega) > 10.0 * z * wrong.standard_error());
}

TEST_CASE("the irradiance estimator counts one shadow ray per sample that faces the light") {
    const mc::Scene scene = mc::shadow_scene();
    mc::Pcg32 rng(2024, 3);
    mc::RayCount rays;
    mc::estimate_irradiance(scene, dvec3(-2.0, 0.3, 0.0), dvec3(0, 0, 1), 64, rng, rays);
    CHECK(rays.shadow == 64);
    CHECK(rays.eye == 0);
    // Below the floor (normal down) or above the light nothing is traced.
    CHECK(mc::estimate_irradiance(scene, dvec3(-2.0, 0.3, 0.0), dvec3(0, 0, -1), 64, rng, rays) == 0.0);
    CHECK(mc::estimate_irradiance(scene, dvec3(0.0, 0.0, 3.0), dvec3(0, 0, 1), 64, rng, rays) == 0.0);
    CHECK(rays.shadow == 64);
}

namespace {

mc::RenderSettings small_render() {
    mc::RenderSettings s;
    s.width = 48;
    s.height = 36;
    s.eye_rays = 2;
    s.shadow_rays = 3;
    s.seed = 2024;
    s.shadow_seed = 2025;
    s.exposure = 1.0;
    return s;
}

bool same_pixels(const mc::Rendering& a, const mc::Rendering& b) {
    return a.image.pixels == b.image.pixels && a.irradiance == b.irradiance;
}

}  // namespace

TEST_CASE("a film point's eye ray passes through the point it came from") {
    const mc::Camera camera = mc::shadow_scene_camera();
    for (const dvec3 p : {dvec3(0.6, 0.0, 0.0), dvec3(-2.0, 0.3, 0.0), dvec3(0.3, 0.2, 1.0)}) {
        const glm::dvec2 f = camera.film_point(p);
        const mc::Ray ray = camera.ray(f.x, f.y);
        const dvec3 to_p = glm::normalize(p - ray.origin);
        CHECK(glm::length(glm::cross(ray.direction, to_p)) <= 1e-12);
        CHECK(glm::dot(ray.direction, to_p) > 0.0);
    }
}

TEST_CASE("a render is the same on 1 2 and 3 threads") {
    const mc::Scene scene = mc::shadow_scene();
    const mc::Camera camera = mc::shadow_scene_camera();
    mc::RenderSettings s = small_render();
    const mc::Rendering one = mc::render(scene, camera, s);
    s.threads = 2;
    const mc::Rendering two = mc::render(scene, camera, s);
    s.threads = 3;
    const mc::Rendering three = mc::render(scene, camera, s);
    CHECK(same_pixels(one, two));
    CHECK(same_pixels(one, three));
    CHECK(one.rays.eye == two.rays.eye);
    CHECK(one.rays.shadow == two.rays.shadow);
    CHECK(one.rays.shadow == three.rays.shadow);
    // and a different seed gives a different image
    s.shadow_seed = 7;
    CHECK(!same_pixels(one, mc::render(scene, camera, s)));
}

TEST_CASE("a region rendered alone is that region of the whole render") {
    const mc::Scene scene = mc::shadow_scene();
    const mc::Camera camera = mc::shadow_scene_camera();
    mc::RenderSettings s = small_render();
    const mc::Rendering whole = mc::render(scene, camera, s);
    s.region = mc::PixelRect{10, 5, 30, 17};
    s.threads = 2;
    const mc::Rendering part = mc::render(scene, camera, s);
    int mismatches = 0, outside_nonzero = 0;
    for (int y = 0; y < s.height; ++y)
        for (int x = 0; x < s.width; ++x) {
            const bool inside = x >= 10 && x < 30 && y >= 5 && y < 17;
            if (inside)
                mismatches += part.image.at(x, y) != whole.image.at(x, y) ||
                              part.irradiance_at(x, y) != whole.irradiance_at(x, y);
            else
                outside_nonzero += part.image.at(x, y) != mc::Color(0.0f) || part.irradiance_at(x, y) != 0.0;
        }
    CHECK(mismatches == 0);
    CHECK(outside_nonzero == 0);
    CHECK(part.rays.eye == 20u * 12u * 2u);
}

TEST_CASE("a render counts every eye ray and every shadow ray") {
    // Looking straight down at open floor: every eye ray meets the floor, and
    // every point there faces the light, so each traces all its shadow rays.
    const mc::Scene scene = mc::shadow_scene();
    const mc::Camera down{dvec3(-2.5, 0.0, 0.5), dvec3(0, 0, -1), dvec3(0.1, 0, 0), dvec3(0, 0.1, 0)};
    const mc::RenderSettings s = small_render();
    const mc::Rendering r = mc::render(scene, down, s);
    CHECK(r.rays.eye == 48u * 36u * 2u);
    CHECK(r.rays.shadow == r.rays.eye * 3u);
}

TEST_CASE("the renders use chapter 0's tone mapping") {
    const mc::Scene scene = mc::shadow_scene();
    const double exposure = mc::shadow_scene_exposure(scene);
    const double below = mc::polygon_irradiance(mc::light_vertices(scene), dvec3(0.0), dvec3(0, 0, 1), 1.0);
    CHECK(exposure * below == doctest::Approx(1.0 / 1.15));
    CHECK(mc::shade(mc::Surface::floor, below, exposure).g == doctest::Approx(1.0 / 1.15));
    CHECK(mc::shade(mc::Surface::floor, 0.0, exposure) == mc::Color(0.0f));
}

TEST_CASE("render rejects impossible settings") {
    const mc::Scene scene = mc::shadow_scene();
    const mc::Camera camera = mc::shadow_scene_camera();
    mc::RenderSettings s = small_render();
    s.shadow_rays = 0;
    CHECK_THROWS_AS(mc::render(scene, camera, s), std::invalid_argument);
    s = small_render();
    s.region = mc::PixelRect{0, 0, 49, 10};
    CHECK_THROWS_AS(mc::render(scene, camera, s), std::invalid_argument);
    s.region = mc::PixelRect{5, 5, 5, 10};
    CHECK_THROWS_AS(mc::render(scene, camera, s), std::invalid_argument);
}

TEST_CASE("the exact pixel values are the exact irradiance averaged over the footprint") {
    const mc::Scene scene = mc::shadow_scene();
    const mc::Camera camera = mc::shadow_scene_camera();
    // On one point a footprint is its centre, and the floor's value there is Lambert's over the visible
    // light.
    const mc::Hit centre = mc::first_hit(scene, camera.ray((100 + 0.5) / 360, (200 + 0.5) / 270));
    REQUIRE(centre.surface == mc::Surface::floor);
    const mc::Footprint one = mc::exact_pixel(scene, camera, 360, 270, 100, 200, 1);
    CHECK(one.mean == mc::shadowed_irradiance(scene, centre.point));
    CHECK(one.variance == 0.0);
    // The blocker's top sees the whole light; its underside and the background see nothing.
    mc::Hit top{mc::Surface::blocker, dvec3(0.3, 0.0, 1.0), dvec3(0, 0, 1)};
    CHECK(mc::exact_irradiance(scene, top) ==
          mc::polygon_irradiance(mc::light_vertices(scene), top.point, top.normal, 1.0));
    top.normal = dvec3(0, 0, -1);
    CHECK(mc::exact_irradiance(scene, top) == 0.0);
    CHECK(mc::exact_irradiance(scene, mc::Hit{}) == 0.0);
    // A pixel wholly in the umbra is 0 at every point of its footprint.
    const dvec3 umbra(0.6, 0.0, 0.0);
    const glm::dvec2 film = camera.film_point(umbra);
    const mc::Footprint dark =
        mc::exact_pixel(scene, camera, 360, 270, std::floor(film.x * 360), std::floor(film.y * 270), 16);
    CHECK(dark.mean == 0.0);
    CHECK(dark.variance == 0.0);
}

TEST_CASE("region_variance is the variance of the region's pixels across whole renders") {
    const mc::Scene scene = mc::shadow_scene();
    const mc::Camera camera = mc::shadow_scene_camera();
    mc::RenderSettings s = small_render();
    const mc::PixelRect rect{20, 18, 26, 22};
    for (const bool vary_eye_rays : {false, true}) {
        std::vector<std::vector<double>> values(6 * 4);
        for (int k = 0; k < 5; ++k) {
            mc::RenderSettings r = s;
            r.shadow_seed = 70 + k;
            if (vary_eye_rays) r.seed = 70 + k;
            const mc::Rendering whole = mc::render(scene, camera, r);
            for (int y = rect.y0, i = 0; y < rect.y1; ++y)
                for (int x = rect.x0; x < rect.x1; ++x) values[i++].push_back(whole.irradiance_at(x, y));
        }
        double mean = 0.0, error2 = 0.0;
        for (const std::vector<double>& v : values) {
            const mc::SampleMoments m = mc::sample_moments(v);
            mean += m.variance / 24;
            error2 += m.variance_standard_error() * m.variance_standard_error();
        }
        s.region = rect;
        const mc::RegionVariance v = mc::region_variance(scene, camera, s, 5, 70, vary_eye_rays);
        CHECK(v.mean == doctest::Approx(mean).epsilon(1e-12));
        CHECK(v.standard_error == doctest::Approx(std::sqrt(error2) / 24).epsilon(1e-12));
        CHECK(v.mean > 0.0);
        s.region.reset();
    }
    s.region = mc::PixelRect{40, 0, 49, 10};
    CHECK_THROWS_AS(mc::region_variance(scene, camera, s, 5, 1, true), std::invalid_argument);
    s.region.reset();
    CHECK_THROWS_AS(mc::region_variance(scene, camera, s, 5, 1, true), std::invalid_argument);
}

TEST_CASE("a render calls the settings' estimator for each eye ray that meets the floor or the blocker") {
    const mc::Scene scene = mc::shadow_scene();
    const mc::Camera camera = mc::shadow_scene_camera();
    mc::RenderSettings s = small_render();
    s.threads = 1;  // the estimator below counts its calls in a plain int
    int calls = 0;
    s.estimator = [&calls](const mc::Scene&, const dvec3&, const dvec3& n, int samples, mc::Pcg32&,
                           mc::RayCount& rays) {
        ++calls;
        rays.shadow += static_cast<std::uint64_t>(samples);
        return n.z > 0.0 ? 2.0 : 3.0;  // the floor and the blocker's top; the blocker's sides
    };
    const mc::Rendering r = mc::render(scene, camera, s);
    int lit = 0;
    bool values_right = true;
    for (int y = 0; y < s.height; ++y)
        for (int x = 0; x < s.width; ++x) {
            const double e = r.irradiance_at(x, y);
            // The mean over 2 eye rays of 0 (missed), 2 or 3: a sum in {0, 2, 3, 4, 5, 6}.
            const double sum = 2.0 * e;
            values_right &= sum == std::round(sum) && sum != 1.0 && sum <= 6.0;
            lit += e > 0.0;
        }
    CHECK(values_right);
    CHECK(lit > 0);
    CHECK(r.rays.shadow == static_cast<std::uint64_t>(calls) * 3u);
    CHECK(static_cast<std::uint64_t>(calls) < r.rays.eye);  // some eye rays miss, or meet the light
}
