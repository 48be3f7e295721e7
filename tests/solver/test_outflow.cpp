// The outflow boundary (solver/boundary/Outflow.hpp): the plan footprint of a mesh that is
// not a rectangle agrees with a brute-force point-in-triangle test; removing grains
// compacts their arrays, contact springs and Verlet lists exactly as a brute-force filter
// of the old state would; SPH particles sliding off a plate leave the run with their mass
// tallied (kept + outflow = released, exactly), none stays beyond the edge, and a
// boundary nothing crosses leaves a run bit-identical.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <iostream>
#include <map>
#include <memory>

#include "DemTestSupport.hpp"
#include "SphCaseSupport.hpp"
#include "solver/boundary/Outflow.hpp"
#include "solver/dem/GrainFill.hpp"

using namespace sabo;
using solver::Vec3;

namespace {

// Deterministic uniform numbers in [0, 1).
struct Lcg {
    std::uint64_t s = 12345;
    double next() {
        s = s * 6364136223846793005ULL + 1442695040888963407ULL;
        return double(s >> 11) * (1.0 / 9007199254740992.0);
    }
};

// Inside triangle t seen from above, by barycentric coordinates; `margin` > 0 shrinks it.
double planDepth(const solver::TriangleSurface& s, std::size_t t, double x, double y) {
    const Vec3 &a = s.nodes[s.triangles[t][0]], &b = s.nodes[s.triangles[t][1]], &c = s.nodes[s.triangles[t][2]];
    const double d = (b.y() - c.y()) * (a.x() - c.x()) + (c.x() - b.x()) * (a.y() - c.y());
    if (d == 0) return -1;
    const double l1 = ((b.y() - c.y()) * (x - c.x()) + (c.x() - b.x()) * (y - c.y())) / d;
    const double l2 = ((c.y() - a.y()) * (x - c.x()) + (a.x() - c.x()) * (y - c.y())) / d;
    return std::min({l1, l2, 1 - l1 - l2});
}

}  // namespace

TEST_CASE("PlanFootprint of a mesh with a notch and a hole equals the brute-force point-in-triangle test",
          "[outflow]") {
    // A 2 x 2 m floor of 20 x 20 quads, tilted (z varies), less a notch at one corner and
    // a hole in the middle; plus a vertical wall outside it, which covers nothing from above.
    const solver::TriangleSurface full = test::floorSurface(1.0, 20);
    solver::TriangleSurface s;
    s.nodes = full.nodes;
    for (Vec3& n : s.nodes) n.z() = 0.3 * n.x() - 0.1 * n.y();
    s.partNames = {"floor", "wall"};
    for (std::size_t t = 0; t < full.triangles.size(); ++t) {
        Vec3 c = Vec3::Zero();
        for (int k = 0; k < 3; ++k) c += full.nodes[full.triangles[t][k]] / 3.0;
        const bool notch = c.x() > 0.5 && c.y() > 0.5, hole = std::abs(c.x()) < 0.2 && std::abs(c.y() + 0.3) < 0.2;
        if (notch || hole) continue;
        s.triangles.push_back(full.triangles[t]);
        s.part.push_back(0);
    }
    const int w0 = int(s.nodes.size());
    for (const Vec3& n : {Vec3(1.5, -1, -2), Vec3(1.5, 1, -2), Vec3(1.5, 1, 2), Vec3(1.5, -1, 2)}) s.nodes.push_back(n);
    s.triangles.push_back({w0, w0 + 1, w0 + 2});
    s.triangles.push_back({w0, w0 + 2, w0 + 3});
    s.part.insert(s.part.end(), {1, 1});
    const solver::PlanFootprint all(s), floorOnly(s, 0), wallOnly(s, 1);
    CHECK(wallOnly.empty());
    CHECK(all.triangleCount() == floorOnly.triangleCount());
    CHECK(floorOnly.lowestZ() == Approx(-0.4));
    Lcg r;
    int agree = 0, inside = 0, tested = 0;
    for (int k = 0; k < 20000; ++k) {
        const double x = -1.3 + 2.9 * r.next(), y = -1.3 + 2.6 * r.next();
        double best = -1;
        for (std::size_t t = 0; t < s.triangles.size(); ++t)
            if (s.part[t] == 0) best = std::max(best, planDepth(s, t, x, y));
        if (std::abs(best) < 1e-7) continue;  // on an edge: either answer is right
        ++tested;
        inside += best > 0;
        agree += (best > 0) == all.contains(x, y) && all.contains(x, y) == floorOnly.contains(x, y);
    }
    INFO(inside << " of " << tested << " random points over the footprint");
    CHECK(agree == tested);
    CHECK(inside > tested / 3);
    CHECK(inside < tested * 9 / 10);
    // Its corners and edges count as inside (closed), beyond them as outside; NaN is never inside.
    CHECK(all.contains(-1.0, -1.0));
    CHECK(all.contains(1.0, 0.0));
    CHECK_FALSE(all.contains(1.0 + 1e-6, 0.0));
    CHECK_FALSE(all.contains(0.75, 0.75));  // the notch
    CHECK_FALSE(all.contains(0.0, -0.3));   // the hole
    CHECK_FALSE(all.contains(std::nan(""), 0.0));
}

TEST_CASE("DemStepper::removeOutside compacts grains, contact springs and Verlet lists as a brute-force filter",
          "[outflow][dem]") {
    using namespace solver::dem;
    DemParams p;
    p.normk = -5.0e3;
    p.wall.stiffness = 5.0e3;
    p.friction = 0.5;
    DemStepper dem(p, {GrainMaterial{}});
    fillLattice(dem.grains(), {.lo = Vec3(-0.1, -0.05, 0.0), .hi = Vec3(0.1, 0.05, 0.06), .spacing = 0.0225,
                               .radiusMin = 0.0095, .radiusMax = 0.0105, .density = 2650.0, .jitter = 0.0005, .seed = 3});
    dem.addWalls(test::floorSurface(0.5, 4), "floor");
    dem.initialize();
    for (int k = 0; k < 40; ++k) dem.advance(2e-3);  // the block settles: contacts and springs
    const Grains before = dem.grains();
    const DemState s0 = dem.state();
    // Remove the grains with x > 0.03 (a box boundary), as the outflow would.
    solver::OutflowBoundary b;
    b.box = solver::OutflowBoundary::Box{Vec3(-1, -1, -1), Vec3(0.03, 1, 1), true};
    const std::size_t removed = dem.removeOutside(b);
    const Grains& G = dem.grains();
    const DemState s1 = dem.state();
    std::vector<std::uint32_t> keep;
    std::map<std::uint32_t, std::uint32_t> renumber;
    double massOut = 0;
    for (std::uint32_t i = 0; i < before.size(); ++i) {
        if (before.x[i].x() > 0.03) massOut += before.m[i];
        else renumber[i] = std::uint32_t(keep.size()), keep.push_back(i);
    }
    REQUIRE(removed == before.size() - keep.size());
    REQUIRE(removed > 10);
    REQUIRE(keep.size() > 10);
    REQUIRE(G.size() == keep.size());
    CHECK(dem.outflow().count == std::int64_t(removed));
    CHECK(dem.outflow().mass == Approx(massOut).epsilon(1e-14));
    bool same = true, springs = true, lists = true;
    const int cap = s0.history.capacity;
    std::size_t listed = 0, springsKept = 0;
    for (std::size_t k = 0; k < keep.size(); ++k) {
        const std::uint32_t i = keep[k];
        springsKept += std::size_t(s0.history.count[i]);
        same &= G.id[k] == before.id[i] && G.x[k] == before.x[i] && G.v[k] == before.v[i] && G.w[k] == before.w[i] &&
                G.f[k] == before.f[i] && G.m[k] == before.m[i] && G.radius[k] == before.radius[i] &&
                s1.xAtBuild[k] == s0.xAtBuild[i];
        springs &= s1.history.count[k] == s0.history.count[i];
        for (int q = 0; q < s0.history.count[i]; ++q) {
            springs &= s1.history.key[k * cap + q] == s0.history.key[i * cap + q];
            springs &= std::memcmp(&s1.history.spring[k * cap + q], &s0.history.spring[i * cap + q],
                                   sizeof(ContactSprings)) == 0;
        }
        std::vector<std::uint32_t> expected;  // the old list, kept partners only, renumbered
        for (std::uint32_t q = s0.neighbourStart[i]; q < s0.neighbourStart[i + 1]; ++q)
            if (renumber.count(s0.neighbours[q])) expected.push_back(renumber[s0.neighbours[q]]);
        const std::vector<std::uint32_t> got(s1.neighbours.begin() + s1.neighbourStart[k],
                                             s1.neighbours.begin() + s1.neighbourStart[k + 1]);
        lists &= got == expected;
        listed += got.size();
    }
    CHECK(same);
    CHECK(springs);
    CHECK(lists);
    CHECK(listed > 0);
    CHECK(springsKept > keep.size());  // the settled block is in contact: springs were moved
    CHECK(s1.neighbourStart.size() == keep.size() + 1);
    CHECK(s1.radiusScale == s0.radiusScale);
    CHECK(s1.contactDuration == s0.contactDuration);
    // The pile runs on with the grains left (the lists stay a superset of its contacts).
    for (int k = 0; k < 20; ++k) dem.advance(2e-3);
    double lowest = 1;
    for (std::size_t i = 0; i < G.size(); ++i) lowest = std::min(lowest, G.x[i].z() - G.radius[i]);
    CHECK(lowest > -0.1 * 0.01);  // none through the floor
}

TEST_CASE("SPH block sliding off a plate: kept + outflow = released, none beyond the edge, and an uncrossed "
          "boundary changes nothing",
          "[outflow][sph]") {
    const double L0 = 0.01;
    // The plate: x, y in [0, 0.2] at z = 0; gravity tilted 24 degrees towards +x.
    const solver::TriangleSurface plate = test::planeSurface({0.1, 0.1, 0.0}, Vec3::UnitX(), Vec3::UnitY(), 0.1, 6, "plate");
    auto makeSolver = [&](std::shared_ptr<const solver::OutflowBoundary> b) {
        solver::SolverConfig c = test::DamBreak2D::config(L0, false, 0.1);
        c.dim = 3;
        c.gravity = {4.0, 0.0, -8.9};
        auto s = std::make_unique<solver::Solver>(c, std::vector<solver::MaterialParams>{test::DamBreak2D::water(20.0)});
        solver::fillBox(s->particles(), {0.02, 0.06, 0.0}, {0.08, 0.14, 0.03}, L0, 3, 0, s->materials()[0]);
        s->addWalls(plate, "plate");
        s->setOutflow(std::move(b));
        s->initialize();
        return s;
    };
    auto over = std::make_shared<solver::OutflowBoundary>();
    over->footprint.emplace(plate);
    const auto s = makeSolver(over);
    const auto& P = s->particles();
    const double m0 = test::totalMass(P);
    const std::size_t n0 = P.size();
    bool beyond = false, countsAdd = true;
    double worst = 0;
    while (s->time() < 0.3) {
        s->step();
        for (const Vec3& x : P.x) beyond |= !(x.x() >= 0 && x.x() <= 0.2 && x.y() >= 0 && x.y() <= 0.2);
        worst = std::max(worst, std::abs(test::totalMass(P) + s->outflow().mass - m0) / m0);
        countsAdd &= P.size() + std::size_t(s->outflow().count) == n0;
    }
    std::cout << "outflow (SPH block off a tilted plate, " << n0 << " particles): " << s->outflow().count
              << " left by t = " << s->time() << " s (" << s->outflow().mass << " kg, " << s->outflow().volume
              << " m3); worst |kept + out - released| / released " << worst << "\n";
    CHECK(s->outflow().count > std::int64_t(n0) / 10);
    CHECK(s->outflow().count < std::int64_t(n0));
    CHECK(s->outflow().volume == Approx(s->outflow().mass / 1000.0).epsilon(1e-12));
    CHECK(worst < 1e-13);
    CHECK(countsAdd);
    CHECK_FALSE(beyond);
    // The ids left are distinct and a subset of the first ones (0 .. n0 - 1).
    std::vector<std::int64_t> ids = P.id;
    std::sort(ids.begin(), ids.end());
    CHECK(std::adjacent_find(ids.begin(), ids.end()) == ids.end());
    CHECK((ids.empty() || (ids.front() >= 0 && ids.back() < std::int64_t(n0))));

    // The floor is a safety net: below it over the plate is a leak (warned of), beside the
    // plate is ordinary outflow over the edge.
    solver::OutflowBoundary net = *over;
    net.floorZ = -1.0;
    CHECK(net.outside(Vec3(0.1, 0.1, -2.0)));
    CHECK(net.belowFloorOnly(Vec3(0.1, 0.1, -2.0)));
    CHECK(net.outside(Vec3(0.5, 0.1, -2.0)));
    CHECK_FALSE(net.belowFloorOnly(Vec3(0.5, 0.1, -2.0)));
    CHECK_FALSE(net.outside(Vec3(0.1, 0.1, -0.5)));
    CHECK_FALSE(net.outside(Vec3(std::nan(""), 0.1, 0.0)));  // a NaN is the divergence check's

    // A boundary no particle reaches: the run is bit-identical to one without a boundary.
    auto far = std::make_shared<solver::OutflowBoundary>();
    far->box = solver::OutflowBoundary::Box{Vec3(-1, -1, -1), Vec3(1, 1, 1), true};
    far->floorZ = -1;
    const auto a = makeSolver(far), b = makeSolver(nullptr);
    for (int k = 0; k < 300; ++k) a->step(), b->step();
    CHECK(a->outflow().count == 0);
    CHECK(a->particles().x == b->particles().x);
    CHECK(a->particles().v == b->particles().v);
    CHECK(a->particles().rho == b->particles().rho);
    CHECK(a->time() == b->time());
}
