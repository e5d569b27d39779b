#include <doctest/doctest.h>

#include <array>
#include <cmath>
#include <numbers>

#include "scene.h"

using mc::dvec3;

TEST_CASE("lambert gives 0.752275 L for a unit square one above the point") {
    const std::array<dvec3, 4> square{dvec3(-0.5, -0.5, 1), dvec3(0.5, -0.5, 1), dvec3(0.5, 0.5, 1),
                                      dvec3(-0.5, 0.5, 1)};
    const double e = mc::polygon_irradiance(square, dvec3(0.0), dvec3(0, 0, 1), 1.0);
    CHECK(e == doctest::Approx(0.752275).epsilon(1e-6));
    CHECK(mc::polygon_irradiance(square, dvec3(0.0), dvec3(0, 0, 1), 3.0) == doctest::Approx(3 * e));
}

TEST_CASE("lambert approaches pi L as the polygon covers the sky") {
    const double s = 1e4;
    const std::array<dvec3, 4> huge{dvec3(-s, -s, 1), dvec3(s, -s, 1), dvec3(s, s, 1), dvec3(-s, s, 1)};
    CHECK(mc::polygon_irradiance(huge, dvec3(0.0), dvec3(0, 0, 1), 1.0) ==
          doctest::Approx(std::numbers::pi).epsilon(1e-3));
}

TEST_CASE("a small light obeys the inverse square law") {
    // A tiny square of area a straight above at distance d: E ~ L a / d^2.
    const double a = 1e-3, h = std::sqrt(a) / 2;
    const std::array<dvec3, 4> tiny{dvec3(-h, -h, 2), dvec3(h, -h, 2), dvec3(h, h, 2), dvec3(-h, h, 2)};
    CHECK(mc::polygon_irradiance(tiny, dvec3(0.0), dvec3(0, 0, 1), 1.0) ==
          doctest::Approx(a / 4).epsilon(1e-5));
}

TEST_CASE("rays meet rectangles only inside them and in front of the origin") {
    const mc::Rectangle r{dvec3(0, 0, 1), dvec3(1, 0, 0), dvec3(0, 2, 0)};
    CHECK(r.area() == doctest::Approx(2.0));
    CHECK(r.normal().z == doctest::Approx(1.0));
    const auto hit = mc::intersect({dvec3(0.5, 1.0, 0), dvec3(0, 0, 1)}, r, 0.0, INFINITY);
    REQUIRE(hit.has_value());
    CHECK(*hit == doctest::Approx(1.0));
    CHECK(!mc::intersect({dvec3(1.5, 1.0, 0), dvec3(0, 0, 1)}, r, 0.0, INFINITY));
    CHECK(!mc::intersect({dvec3(0.5, 1.0, 0), dvec3(0, 0, -1)}, r, 0.0, INFINITY));
    CHECK(!mc::intersect({dvec3(0.5, 1.0, 0), dvec3(0, 0, 1)}, r, 0.0, 0.5));
    CHECK(!mc::intersect({dvec3(0.5, 1.0, 0), dvec3(1, 0, 0)}, r, 0.0, INFINITY));
}

TEST_CASE("the shadow scene has an umbra a penumbra and lit floor") {
    const mc::Scene scene = mc::shadow_scene();
    const auto light = mc::light_vertices(scene);
    CHECK(scene.light.normal().z == doctest::Approx(-1.0));
    auto visible_fraction = [&](dvec3 x) {
        int seen = 0, n = 64;
        for (int i = 0; i < n; ++i)
            for (int j = 0; j < n; ++j)
                seen += mc::visible(scene, x, scene.light.point((i + 0.5) / n, (j + 0.5) / n));
        return seen / double(n * n);
    };
    CHECK(visible_fraction(dvec3(0.6, 0.0, 0.0)) == 0.0);         // umbra
    CHECK(visible_fraction(dvec3(-2.0, 0.0, 0.0)) == 1.0);        // lit
    const double half = visible_fraction(dvec3(-0.2, 0.0, 0.0));  // the blocker's edge halves the light
    CHECK(half == doctest::Approx(0.5));
    CHECK(mc::polygon_irradiance(light, dvec3(0.0), dvec3(0, 0, 1), 1.0) > 0.0);
}

TEST_CASE("the exact shadowed irradiance matches lambert where lit and is 0 in the umbra") {
    const mc::Scene scene = mc::shadow_scene();
    const auto light = mc::light_vertices(scene);
    const dvec3 up(0, 0, 1);
    for (const dvec3 x : {dvec3(-2.0, 0.3, 0.0), dvec3(2.5, -1.0, 0.0), dvec3(0.0, 1.6, 0.0)})
        CHECK(mc::shadowed_irradiance(scene, x) ==
              doctest::Approx(mc::polygon_irradiance(light, x, up, 1.0)));
    CHECK(mc::shadowed_irradiance(scene, dvec3(0.6, 0.0, 0.0)) == 0.0);
    CHECK(mc::shadowed_irradiance(scene, dvec3(0.3, 0.2, 0.0)) == 0.0);
}

TEST_CASE("the exact shadowed irradiance matches a fine quadrature over the light") {
    // Midpoint rule over the light's area, n x n points, with the visibility test.
    const mc::Scene scene = mc::shadow_scene();
    const dvec3 up(0, 0, 1);
    for (const dvec3 x : {dvec3(-0.2, 0.0, 0.0), dvec3(-0.25, 0.55, 0.0), dvec3(1.2137, -0.9071, 0.0)}) {
        const int n = 400;
        double sum = 0.0;
        for (int i = 0; i < n; ++i)
            for (int j = 0; j < n; ++j) {
                const dvec3 y = scene.light.point((i + 0.5) / n, (j + 0.5) / n);
                const dvec3 d = y - x;
                const double r2 = glm::dot(d, d);
                if (mc::visible(scene, x, y))
                    sum += glm::dot(up, d) * glm::dot(-scene.light.normal(), d) / (r2 * r2);
            }
        const double quadrature = sum * scene.light.area() / (n * n);
        const double exact = mc::shadowed_irradiance(scene, x);
        CAPTURE(x.x);
        CHECK(exact > 0.0);
        CHECK(std::abs(quadrature - exact) <= 2e-3 * exact);
    }
}
