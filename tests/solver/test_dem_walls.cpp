// DEM grains against rigid FEM triangles (docs/physics.md section 5): edge and vertex contacts,
// the per-part reaction force, and thread-count independence of the DEM step.
#include <catch2/catch.hpp>
#include <cmath>
#include <iostream>
#include <memory>
#include <numbers>
#include <tuple>
#include <omp.h>

#include "DemTestSupport.hpp"
#include "solver/dem/GrainFill.hpp"
#include "solver/dem/GrainLoop.hpp"

using namespace sabo::solver;
using namespace sabo::solver::dem;

namespace {

DemParams elasticWallParams() {
    DemParams p;
    p.gravity = Vec3::Zero();
    p.wall.stiffness = 1.0e6;  // peak overlap 0.5 % of R: the normal hardly turns during contact
    p.wall.damping = 0.0;
    p.wall.friction = 0.0;
    p.step_fraction = 0.01;
    return p;
}

// Penalty walls against a soft grain (E 1e5 Pa, r 0.01 m, rho 2650), no gravity or friction,
// grain pairs softer than the walls so that the walls set the DEM step.
struct PenaltyWallCase {
    DemParams p;
    GrainMaterial soft;
    double r = 0.01, rho = 2650.0, K = 0.0, m = 0.0;
    explicit PenaltyWallCase(double sofscl, double damping) {
        p.normk = 0.001;
        p.gravity = Vec3::Zero();
        p.wall.sofscl = sofscl;
        p.wall.damping = damping;
        p.wall.friction = 0.0;
        soft.youngs_modulus = 1.0e5;
        K = soft.bulkModulus();
        m = rho * 4.0 / 3.0 * std::numbers::pi * r * r * r;
    }
    // omega of the penalty alpha K A / l_max of a right isosceles triangle with legs `leg`.
    double omegaSegment(double leg) const {
        return std::sqrt(p.wall.penalty_alpha * K * (0.5 * leg * leg / (std::sqrt(2.0) * leg)) / m);
    }
};

}  // namespace

TEST_CASE("a grain bounces elastically off a plate's edge and corner along the contact normal", "[dem]") {
    // A 0.1 m square plate (two triangles) at z = 0. The grain falls past the edge x = 0.05
    // (offset 0.5 R outwards), or past the corner (0.05, 0.05), so the closest feature is the
    // edge or the vertex: the impulse points from that feature to the centre at impact. A
    // soft contact lets the sphere roll round the edge a little while it is pressed in, so
    // the rebound matches the rigid reflection only as the stiffness grows (4 % of v0 off at
    // 1e4 N/m, our measurement); we assert 2 % at 1e6 N/m.
    const double r = 0.01, v0 = 0.5;
    for (const bool corner : {false, true}) {
        DemStepper dem(elasticWallParams(), {GrainMaterial{}});
        const Vec3 start(0.05 + 0.5 * r, corner ? 0.05 + 0.5 * r : 0.0, 0.02);
        dem.grains().add(start, Vec3(0, 0, -v0), r, 2650.0, 0);
        dem.addWalls(sabo::test::floorSurface(0.05, 1, "plate"));
        dem.initialize();
        Grains& G = dem.grains();
        bool touched = false;
        for (int s = 0; s < 200000 && !(touched && G.wallContacts[0] == 0); ++s) {
            dem.advance(dem.criticalStep(), 1);
            touched = touched || G.wallContacts[0] > 0;
        }
        REQUIRE(touched);
        // Impact normal: from the edge/vertex to the centre when the sphere first touches it.
        const Vec3 feature(0.05, corner ? 0.05 : start.y(), 0.0);
        const Vec3 offset = start - feature;
        const double lateral = corner ? std::hypot(offset.x(), offset.y()) : offset.x();
        const double zTouch = std::sqrt(r * r - lateral * lateral);
        const Vec3 n = Vec3(offset.x(), corner ? offset.y() : 0.0, zTouch).normalized();
        const Vec3 vIn(0, 0, -v0), vOut = vIn - 2.0 * vIn.dot(n) * n;  // elastic reflection
        std::cout << "DEM " << (corner ? "corner" : "edge") << " bounce: v = " << G.v[0].transpose()
                  << " (reflection " << vOut.transpose() << "), |v|/v0 = " << G.v[0].norm() / v0 << "\n";
        CHECK(G.v[0].norm() == Approx(v0).epsilon(1e-3));
        CHECK((G.v[0] - vOut).norm() < 0.02 * v0);
    }
}

TEST_CASE("the floor carries the weight of a resting pile as its part force", "[dem]") {
    DemParams p;
    p.normk = -5.0e3;
    p.wall.stiffness = 5.0e3;
    p.wall.damping = 0.7;
    DemStepper dem(p, {GrainMaterial{}});
    const double s = 0.0125;
    fillLattice(dem.grains(), {.lo = Vec3(0, 0, 0), .hi = Vec3(4 * s, 4 * s, 3 * s), .spacing = s, .radiusMin = 0.0045,
                               .radiusMax = 0.0055, .density = 2650.0, .jitter = 0.0005, .seed = 2});
    const int box = dem.addWalls(openBox(Vec3(0, 0, 0), Vec3(4 * s, 4 * s, 0.2), 3), "box");
    dem.initialize();
    dem.advance(1.0);
    double weight = 0.0;
    for (double m : dem.grains().m) weight += m * 9.81;
    Vec3 total = Vec3::Zero();
    for (const Vec3& f : dem.partForces()) total += f;
    const Vec3 floor = dem.partForces()[box];  // "floor" is the box's first part
    std::cout << "DEM pile of " << dem.grains().size() << " grains: floor force " << floor.transpose()
              << " N, all parts " << total.transpose() << " N, weight " << weight << " N\n";
    CHECK(dem.partNames()[box] == "floor");
    CHECK(total.z() == Approx(-weight).epsilon(1e-3));
    CHECK(std::abs(total.x()) < 1e-3 * weight);
    CHECK(floor.z() < -0.5 * weight);  // the side walls carry the rest through friction
}

TEST_CASE("a DEM run is bit-identical for one and two threads", "[dem]") {
    auto run = [](int threads) {
        omp_set_num_threads(threads);
        DemParams p;
        p.normk = -2.0e4;
        p.wall.stiffness = 2.0e4;
        DemStepper dem(p, {GrainMaterial{}});
        const double s = 0.0105;
        fillLattice(dem.grains(), {.lo = Vec3(0, 0, 0.001), .hi = Vec3(10 * s, 10 * s, 12 * s), .spacing = s,
                                   .radiusMin = 0.0045, .radiusMax = 0.005, .density = 2650.0, .jitter = 0.0001,
                                   .seed = 9});
        dem.addWalls(openBox(Vec3(0, 0, 0), Vec3(20 * s, 10 * s, 0.3), 3));
        dem.initialize();
        REQUIRE(dem.grains().size() >= std::size_t(minParallelGrains));
        dem.advance(0.1);
        return dem;
    };
    const int saved = omp_get_max_threads();
    const DemStepper a = run(1), b = run(2);
    omp_set_num_threads(saved);
    int contacts = 0;
    bool same = true;
    for (std::size_t i = 0; i < a.grains().size(); ++i) {
        same = same && a.grains().x[i] == b.grains().x[i] && a.grains().w[i] == b.grains().w[i];
        contacts += a.grains().contacts[i];
    }
    std::cout << "DEM determinism: " << a.grains().size() << " grains, " << contacts / 2 << " contacts after "
              << a.substepCount() << " sub-steps\n";
    CHECK(contacts > 100);
    CHECK(same);
    CHECK(a.partForces() == b.partForces());
}

TEST_CASE("the DEM step resolves the wall triangles in reach, and shortens within an advance when a stiffer one comes in reach",
          "[dem]") {
    // Penalty walls K_c = alpha K A / l_max (no soft part): a finely divided plate and, 0.5 m
    // away, one of two large triangles, 200 times stiffer. On the fine plate the step is the
    // fine plate's; a grain falling onto the large one from out of reach starts at the step of
    // the grain-grain bound and must cut it when the large triangles enter its lists.
    const PenaltyWallCase c(0.0, 0.0);
    const DemParams& p = c.p;
    const GrainMaterial& soft = c.soft;
    const double r = c.r, rho = c.rho;
    const double fineStep = p.step_fraction * std::numbers::pi / c.omegaSegment(0.005);
    const double coarseStep = p.step_fraction * std::numbers::pi / c.omegaSegment(1.0);
    auto walls = [](DemStepper& dem) {
        dem.addWalls(sabo::test::planeSurface(Vec3::Zero(), Vec3::UnitX(), Vec3::UnitY(), 0.05, 20, "fine"));
        dem.addWalls(sabo::test::planeSurface(Vec3(1.0, 0, 0), Vec3::UnitX(), Vec3::UnitY(), 0.5, 1, "coarse"));
    };
    {
        DemStepper dem(p, {soft});
        dem.grains().add(Vec3(0.001, 0.002, r), Vec3::Zero(), r, rho, 0);
        walls(dem);
        dem.initialize();
        CHECK(dem.criticalStep() == Approx(fineStep).epsilon(1e-9));
        CHECK(dem.criticalStep() > 10.0 * coarseStep);
    }
    const double v0 = 0.05, gap = 0.004, tEnd = 2.0 * gap / v0 + 0.01;
    auto drop = [&](bool ownSteps) {
        DemStepper dem(p, {soft});
        dem.grains().add(Vec3(1.0, 0.01, r + gap), Vec3(0, 0, -v0), r, rho, 0);
        walls(dem);
        dem.initialize();
        const double before = dem.criticalStep();
        int substeps = 0;
        if (ownSteps)  // the large triangles' step throughout
            for (int s = 0, n = int(std::ceil(tEnd / coarseStep)); s < n; ++s) substeps += dem.advance(tEnd / n, 1);
        else
            substeps = dem.advance(tEnd);  // one call: its sub-steps start at `before`
        return std::tuple{before, substeps, dem.grains().v[0], dem.grains().x[0]};
    };
    const auto [before, substeps, v, x] = drop(false);
    const auto [ownBefore, ownSubsteps, vOwn, xOwn] = drop(true);
    std::cout << "DEM step in reach: fine plate " << fineStep << " s, large triangles " << coarseStep
              << " s; a drop onto them in one advance starts at " << before << " s and takes " << substeps
              << " sub-steps (" << ownSubsteps << " at the large triangles' step), rebounds at " << v.z() << " m/s ("
              << vOwn.z() << " m/s in the large triangles' own steps; elastic " << v0 << ")\n";
    CHECK(before > 10.0 * coarseStep);
    CHECK(substeps > 4 * int(tEnd / before));  // the contact was stepped at the large triangles' step
    CHECK(v.z() == Approx(v0).epsilon(2e-3));
    CHECK(v.z() == Approx(vOwn.z()).epsilon(1e-3));
    CHECK((x - xOwn).norm() < 1e-3 * r);
}

TEST_CASE("on a penalty wall the DEM step resolves a contact as the soft constraint does, and the rebound keeps the damping's restitution",
          "[dem]") {
    // Penalty rule with its soft part (SOFSCL 0.1): the soft part resolves a contact at
    // omega h = sqrt(0.1) by construction, and the step lets the segment part reach the same,
    // twice step_fraction's 0.05 x pi. A drop onto the wall (damping 0.2 of critical) rebounds
    // at the linear spring-dashpot's e = exp(-pi zeta / sqrt(1 - zeta^2)) whatever the step.
    const PenaltyWallCase c(DemWallParams{}.sofscl, 0.2);
    const DemParams& p = c.p;
    const GrainMaterial& soft = c.soft;
    const double r = c.r, rho = c.rho;
    const double omegaSeg = c.omegaSegment(0.5);  // the plane of 2 x 2 quads of half size 0.5
    const double v0 = 0.05, gap = 0.004, tEnd = 2.0 * gap / v0 + 0.02;
    const double zeta = p.wall.damping, e = std::exp(-std::numbers::pi * zeta / std::sqrt(1.0 - zeta * zeta));
    // A grain on the plane at height z moving down at v; advance(outer, 0) sub-steps as the
    // step rule asks, advance(outer, n) at a fixed step.
    auto stepper = [&](double z, double v) {
        auto dem = std::make_unique<DemStepper>(p, std::vector<GrainMaterial>{soft});
        dem->grains().add(Vec3(0.01, 0.02, z), Vec3(0, 0, -v), r, rho, 0);
        dem->addWalls(sabo::test::planeSurface(Vec3::Zero(), Vec3::UnitX(), Vec3::UnitY(), 0.5, 2, "plane"));
        dem->initialize();
        return dem;
    };
    auto drop = [&](double fixedStep) {
        auto dem = stepper(r + gap, v0);
        const double outer = 4.0 * std::sqrt(0.1) / omegaSeg;  // an SPH-like outer step
        const int substeps = fixedStep > 0.0 ? int(std::ceil(outer / fixedStep)) : 0;
        for (double t = 0.0; t < tEnd; t += outer) dem->advance(outer, substeps);
        return dem->grains().v[0].z();
    };
    const double step = stepper(r, 0.0)->criticalStep();  // a grain on the wall: the step its contact gets
    const double vNew = drop(0.0);
    const double vOld = drop(0.05 * std::numbers::pi / omegaSeg);  // step_fraction 0.05 of the segment's t_c
    std::cout << "DEM penalty wall: step " << step << " s = " << step * omegaSeg
              << " / omega_seg (sqrt(SOFSCL) = " << std::sqrt(0.1) << "); rebound " << vNew / v0 << " v0 ("
              << vOld / v0 << " v0 at 0.05 t_c; e = " << e << ")\n";
    CHECK(step * omegaSeg == Approx(std::sqrt(0.1)).epsilon(1e-9));
    CHECK(vNew / v0 == Approx(e).epsilon(0.05));
    CHECK(vNew == Approx(vOld).epsilon(0.05));
}
