// Scattered points -> surface (terrain/Interpolate): exactness, convergence, hull handling.
#include "core/Error.hpp"
#include "terrain/Interpolate.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <functional>
#include <iostream>
#include <random>

using namespace sabo;

namespace {

const std::vector<InterpolationMethod> kMethods{
    InterpolationMethod::NaturalNeighbour, InterpolationMethod::Linear, InterpolationMethod::SibsonC1};

// UTM-sized coordinates, as real data has them (catches loss of digits far from the origin).
constexpr double kX0 = 551000.0, kY0 = 3141000.0;

PointCloud randomPoints(std::size_t n, unsigned seed, double w, double h,
                        const std::function<double(double, double)>& f) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> ux(0, w), uy(0, h);
    PointCloud c;
    c.crs = Crs::fromUserInput("EPSG:32652");
    for (std::size_t k = 0; k < n; ++k) {
        const double x = ux(rng), y = uy(rng);
        c.x.push_back(kX0 + x);
        c.y.push_back(kY0 + y);
        c.z.push_back(f(x, y));
    }
    return c;
}

// Jittered lattice of m x m points on [0, L]^2 including the four corners, so the hull is the
// square and the spacing h = L / (m - 1) is controlled.
PointCloud jitteredGrid(int m, double L, unsigned seed, const std::function<double(double, double)>& f) {
    std::mt19937 rng(seed);
    const double h = L / (m - 1);
    std::uniform_real_distribution<double> jitter(-0.3 * h, 0.3 * h);
    PointCloud c;
    c.crs = Crs::fromUserInput("EPSG:32652");
    for (int j = 0; j < m; ++j)
        for (int i = 0; i < m; ++i) {
            const bool edgeX = i == 0 || i == m - 1, edgeY = j == 0 || j == m - 1;
            const double x = i * h + (edgeX ? 0 : jitter(rng));
            const double y = j * h + (edgeY ? 0 : jitter(rng));
            c.x.push_back(kX0 + x);
            c.y.push_back(kY0 + y);
            c.z.push_back(f(x, y));
        }
    return c;
}

}  // namespace

TEST_CASE("interpolation: method names round-trip", "[interpolate]") {
    for (auto m : kMethods) CHECK(methodFromString(toString(m)) == m);
    CHECK(toString(InterpolationMethod::NaturalNeighbour) == "natural_neighbour");
    CHECK(toString(InterpolationMethod::SibsonC1) == "sibson_c1");
    CHECK_FALSE(methodFromString("kriging").has_value());
}

TEST_CASE("interpolation: every method reproduces a plane and the data points", "[interpolate]") {
    auto plane = [](double x, double y) { return 120.0 + 0.31 * x - 0.17 * y; };
    const auto cloud = randomPoints(600, 11, 900, 700, plane);
    const SurfaceInterpolator s(cloud);
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> ux(0, 900), uy(0, 700);
    for (auto m : kMethods) {
        double worst = 0;
        int inside = 0;
        for (int k = 0; k < 3000; ++k) {
            const double x = ux(rng), y = uy(rng);
            if (auto v = s.at(kX0 + x, kY0 + y, m)) {
                ++inside;
                worst = std::max(worst, std::abs(*v - plane(x, y)) / std::abs(plane(x, y)));
            }
        }
        double worstAtData = 0;
        for (std::size_t i = 0; i < cloud.size(); ++i)
            worstAtData = std::max(worstAtData, std::abs(*s.at(cloud.x[i], cloud.y[i], m) - cloud.z[i]));
        std::cout << toString(m) << ": plane max relative error " << worst << " over " << inside
                  << " queries; max error at data points " << worstAtData << " m\n";
        CHECK(inside > 2700);  // the hull of 600 random points covers most of the box
        CHECK(worst < 1e-9);
        CHECK(worstAtData == 0.0);
    }
}

TEST_CASE("interpolation: RMS error on a quadratic falls with h^2", "[interpolate]") {
    // f has curvature in every direction and a saddle term; h halves between levels, so a
    // second-order method's RMS error should drop by ~4 per level.
    auto f = [](double x, double y) { return 0.002 * x * x + 0.001 * x * y - 0.0015 * y * y; };
    const double L = 500;
    for (auto m : kMethods) {
        std::vector<double> rms;
        for (int level : {17, 33, 65}) {
            const SurfaceInterpolator s(jitteredGrid(level, L, 3, f));
            double sum2 = 0;
            int count = 0;
            for (int j = 0; j < 60; ++j)
                for (int i = 0; i < 60; ++i) {
                    const double x = 25 + (L - 50) * (i + 0.5) / 60, y = 25 + (L - 50) * (j + 0.5) / 60;
                    const auto v = s.at(kX0 + x, kY0 + y, m);
                    REQUIRE(v);
                    sum2 += (*v - f(x, y)) * (*v - f(x, y));
                    ++count;
                }
            rms.push_back(std::sqrt(sum2 / count));
        }
        const double r1 = rms[0] / rms[1], r2 = rms[1] / rms[2];
        std::cout << toString(m) << ": RMS error at h = 31.25, 15.6, 7.8 m: " << rms[0] << ", "
                  << rms[1] << ", " << rms[2] << " m; ratios " << r1 << ", " << r2 << "\n";
        CHECK(r1 > 3.0);
        CHECK(r2 > 3.0);
    }
}

TEST_CASE("interpolation: grid is NaN outside the hull and matches point queries", "[interpolate]") {
    auto f = [](double x, double y) { return 50 + 10 * std::sin(x / 60) * std::cos(y / 45); };
    const auto cloud = randomPoints(400, 21, 600, 400, f);
    const SurfaceInterpolator s(cloud);
    const auto hull = s.hull();
    CHECK(signedArea(hull) > 0);  // counter-clockwise
    const BoundingBox hb = s.hullBox();
    BoundingBox pb;
    for (std::size_t i = 0; i < cloud.size(); ++i) pb.add({cloud.x[i], cloud.y[i]});
    CHECK(hb.xmin == pb.xmin);
    CHECK(hb.xmax == pb.xmax);
    CHECK(hb.ymin == pb.ymin);
    CHECK(hb.ymax == pb.ymax);
    // Convexity: every data point is left of (or on) every counter-clockwise hull edge.
    for (std::size_t e = 0; e < hull.size(); ++e) {
        const Vec2 a = hull[e], b = hull[(e + 1) % hull.size()];
        for (std::size_t i = 0; i < cloud.size(); ++i)
            REQUIRE(cross(b - a, Vec2{cloud.x[i], cloud.y[i]} - a) >= -1e-6);
    }

    // A grid larger than the data on every side.
    BoundingBox big = pb;
    big.add({pb.xmin - 40, pb.ymin - 40});
    big.add({pb.xmax + 40, pb.ymax + 40});
    const GridSpec spec = GridSpec::covering(big, 5.0);
    for (auto m : kMethods) {
        const Heightfield hf = s.grid(spec, m);
        CHECK(hf.crs().epsg() == 32652);
        std::size_t mismatched = 0, validOutside = 0, inside = 0, peeled = 0;
        for (int j = 0; j < spec.ny; ++j)
            for (int i = 0; i < spec.nx; ++i) {
                const double x = spec.centreX(i), y = spec.centreY(j);
                const auto v = s.at(x, y, m);
                const bool in = insideRing(hull, {x, y});
                if (!in && hf.valid(i, j)) ++validOutside;
                inside += in;
                peeled += in && !hf.valid(i, j);
                if (v.has_value() != hf.valid(i, j) || (v && static_cast<float>(*v) != hf.at(i, j)))
                    ++mismatched;
            }
        INFO(toString(m) << ": " << peeled << " of " << inside << " cells inside the hull peeled off its rim");
        CHECK(mismatched == 0);
        CHECK(validOutside == 0);
        // Random points leave a few long hull edges; the peel takes their slivers only.
        CHECK(peeled > 0);
        CHECK(double(peeled) < 0.05 * double(inside));
        CHECK(hf.validCount() > 0);
        CHECK(hf.validCount() < static_cast<std::size_t>(spec.nx) * spec.ny);
        CHECK_FALSE(s.at(pb.xmin - 1, pb.ymin - 1, m).has_value());
    }
}

TEST_CASE("interpolation: C0 methods and clamped Sibson C1 stay within the data range at a breakline",
          "[interpolate]") {
    // A 20 m step (a scarp): Sibson's C1 term alone overshoots on both sides of it.
    auto step = [](double x, double) { return x < 150 ? 0.0 : 20.0; };
    const auto cloud = jitteredGrid(31, 300, 9, step);
    const SurfaceInterpolator s(cloud);
    const GridSpec spec = GridSpec::covering(s.hullBox(), 1.0);
    for (auto m : kMethods) {
        const auto range = s.grid(spec, m).range();
        REQUIRE(range);
        INFO(toString(m) << ": range " << range->first << " .. " << range->second);
        CHECK(range->first >= 0.0);
        CHECK(range->second <= 20.0);
    }
}

TEST_CASE("interpolation: too few points or a line cannot make a surface", "[interpolate]") {
    PointCloud line;
    for (int i = 0; i < 5; ++i) {
        line.x.push_back(i);
        line.y.push_back(2.0 * i);
        line.z.push_back(1);
    }
    CHECK_THROWS_AS(SurfaceInterpolator(line), InputError);
}

TEST_CASE("leave-out check: exact on a plane, reproducible by seed", "[interpolate]") {
    auto plane = [](double x, double y) { return 10 + 0.2 * x + 0.05 * y; };
    const auto flat = randomPoints(1000, 4, 500, 500, plane);
    for (auto m : kMethods) {
        const auto r = leaveOutCheck(flat, 0.1, 1, m);
        CHECK(r.withheld <= 100);
        CHECK(r.withheld > 80);  // most withheld points lie inside the hull of the rest
        CHECK(r.rmse < 1e-9);
    }
    auto wavy = [](double x, double y) { return 30 * std::sin(x / 40) + 20 * std::cos(y / 35); };
    const auto rough = randomPoints(1000, 4, 500, 500, wavy);
    const auto a = leaveOutCheck(rough, 0.05, 7, InterpolationMethod::NaturalNeighbour);
    const auto b = leaveOutCheck(rough, 0.05, 7, InterpolationMethod::NaturalNeighbour);
    const auto c = leaveOutCheck(rough, 0.05, 8, InterpolationMethod::NaturalNeighbour);
    CHECK(a.rmse == b.rmse);
    CHECK(a.withheld == b.withheld);
    CHECK(a.rmse != c.rmse);
    CHECK(a.rmse > 0);
    CHECK(a.maxAbs >= a.rmse);
    CHECK_THROWS_AS(leaveOutCheck(rough, 1.5, 1, InterpolationMethod::Linear), InputError);
    // All three methods in one call: each as computed by hand from the withheld points.
    const auto all = leaveOutCheck(rough, 0.05, 7, kMethods);
    REQUIRE(all.size() == kMethods.size());
    const auto out = leaveOutSelection(rough.size(), 0.05, 7);
    std::vector<bool> held(rough.size(), false);
    for (std::size_t i : out) held[i] = true;
    PointCloud rest;
    for (std::size_t i = 0; i < rough.size(); ++i)
        if (!held[i]) rest.x.push_back(rough.x[i]), rest.y.push_back(rough.y[i]), rest.z.push_back(rough.z[i]);
    const SurfaceInterpolator byHand(rest);
    for (std::size_t k = 0; k < kMethods.size(); ++k) {
        double sum2 = 0, worst = 0;
        std::size_t n = 0;
        for (std::size_t i : out)
            if (auto v = byHand.at(rough.x[i], rough.y[i], kMethods[k])) {
                sum2 += (*v - rough.z[i]) * (*v - rough.z[i]);
                worst = std::max(worst, std::abs(*v - rough.z[i]));
                ++n;
            }
        INFO(toString(kMethods[k]));
        CHECK(all[k].withheld == n);
        CHECK(all[k].rmse == Approx(std::sqrt(sum2 / double(n))).epsilon(1e-12));
        CHECK(all[k].maxAbs == worst);
    }

    auto sel = leaveOutSelection(1000, 0.05, 7);
    CHECK(sel == leaveOutSelection(1000, 0.05, 7));
    CHECK(sel.size() == 50);
    std::sort(sel.begin(), sel.end());
    CHECK(std::adjacent_find(sel.begin(), sel.end()) == sel.end());  // distinct
    CHECK(sel.back() < 1000);
}
