// The analysis stage's computations on synthetic inputs with known answers
// (issue: a cone of particles, a box of deposit straddling two zones, a monitor with
// grains removed by a known depth, Takahashi against hand values, a front at a known
// speed).
#include "pipeline/analyse/DepositMap.hpp"
#include "pipeline/measures/Deposition.hpp"
#include "pipeline/measures/Erosion.hpp"
#include "pipeline/measures/FrontTracker.hpp"
#include "pipeline/analyse/ProbeTable.hpp"
#include "pipeline/analyse/Takahashi.hpp"
#include "core/Error.hpp"
#include "TestSupport.hpp"
#include "SyntheticDem.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <fstream>
#include <iostream>

using namespace sabo;
using namespace sabo::analysis;

namespace {

// A flat valid DEM of 1 m cells over [0, n] x [0, n].
Heightfield flatDem(int n, double cell = 1.0) {
    return test::functionDem(0, n * cell, cell, n, [](double, double) { return 10.0; });
}

Zone polygonZone(const std::string& name, Ring ring) {
    Zone z;
    z.name = name;
    z.kind = GeometryKind::Polygon;
    z.rings = {std::move(ring)};
    return z;
}

}  // namespace

TEST_CASE("a cone of particles gives its volume and apex depth", "[analysis][deposit]") {
    // Cone of height H = 3 m, radius R = 10 m at the cell centre (25.5, 25.5), as columns of particles on a
    // 0.25 m lattice, each carrying the cone's height over its own 0.0625 m2.
    const double H = 3, R = 10, d = 0.25;
    const Heightfield dem = flatDem(50);
    DepositParticles p;
    for (double x = d / 2; x < 50; x += d)
        for (double y = d / 2; y < 50; y += d) {
            const double r = std::hypot(x - 25.5, y - 25.5);
            if (r < R) {
                p.position.push_back({x, y});
                p.volume.push_back(H * (1 - r / R) * d * d);
            }
        }
    const Deposit dep = depositFromParticles(dem, p);
    const double exact = M_PI * R * R * H / 3;
    std::cout << "cone: volume " << dep.volume << " m3 (exact " << exact << ")\n";
    CHECK(dep.volume == Approx(exact).epsilon(0.005));  // lattice sampling of the cone
    CHECK(dep.offTerrainVolume == 0);
    // The deepest cell is the apex's. Bilinear spreading makes the raster the cone
    // averaged with a tent of one cell each way: at the apex that average is
    // H (1 - E[r] / R) for (u, v) tent-distributed; computed here by quadrature.
    double tentMean = 0;
    const int q = 400;
    for (int a = 0; a < q; ++a)
        for (int b = 0; b < q; ++b) {
            const double u = -1 + (a + 0.5) * 2.0 / q, v = -1 + (b + 0.5) * 2.0 / q;
            tentMean += (1 - std::abs(u)) * (1 - std::abs(v)) * H * (1 - std::hypot(u, v) / R) * (4.0 / q / q);
        }
    std::cout << "cone apex: raster " << dep.maxDepth << " m, tent-averaged cone " << tentMean << " m\n";
    CHECK(dep.maxDepth == Approx(tentMean).epsilon(0.01));
    CHECK(dep.maxAt.x == 25.5);
    CHECK(dep.maxAt.y == 25.5);
}

TEST_CASE("particle volume is conserved exactly, also at the edge of the valid area", "[analysis][deposit]") {
    Heightfield dem = flatDem(20);
    for (int j = 0; j < 20; ++j)
        for (int i = 10; i < 20; ++i) dem.at(i, j) = NAN;  // east half has no terrain
    DepositParticles p;
    p.position = {{3.3, 4.7}, {9.8, 10.2}, {10.1, 5.0}, {0.1, 19.9}, {15.0, 5.0}, {-4.0, 3.0}};
    p.volume = {1.0, 2.0, 4.0, 8.0, 16.0, 32.0};
    const Deposit dep = depositFromParticles(dem, p);
    // (10.1, 5.0) lies in a nodata cell but beside valid centres: its volume moves onto them.
    CHECK(dep.volume == Approx(15.0).epsilon(1e-12));
    CHECK(dep.offTerrainVolume == Approx(48.0).epsilon(1e-12));
    CHECK(std::isnan(dep.depth.at(15, 10)));
}

TEST_CASE("a mixture deposit counts grains and the slurry in their pores once", "[analysis][deposit]") {
    // Three 1 m cells, each with 1 m3 of grains' solid (bed porosity 0.4: 1.667 m3 of bulk,
    // 0.667 m3 of pores) and 0, 0.5 and 1.2 m3 of liquid; a fourth with liquid only, a fifth
    // where a pre-event bed of 0.6 m3 of solid was. At each centre, so nothing is shared.
    const Heightfield dem = flatDem(10);
    auto at = [](double x) { return Vec2{x + 0.5, 4.5}; };
    DepositParticles liquid, solid, before;
    for (int c = 0; c < 3; ++c) solid.position.push_back(at(c)), solid.volume.push_back(1.0);
    liquid.position = {at(1), at(2), at(3)};
    liquid.volume = {0.5, 1.2, 0.3};
    before.position = {at(4)};
    before.volume = {0.6};
    const Deposit d = depositOfMixture(dem, liquid, solid, before, 0.4);
    const double bulk = 1.0 / 0.6;
    CHECK(d.depth.at(0, 5) == Approx(bulk));         // dry grains: solid with its pores
    CHECK(d.depth.at(1, 5) == Approx(bulk));         // the liquid fills part of the pores: the same bulk
    CHECK(d.depth.at(2, 5) == Approx(2.2));          // more than fills them: solid + liquid
    CHECK(d.depth.at(3, 5) == Approx(0.3));          // liquid alone
    CHECK(d.depth.at(4, 5) == Approx(-0.6 * bulk));  // the bed taken away
    CHECK(d.volume == Approx(2 * bulk + 2.2 + 0.3 - 0.6 * bulk));
    // Summing the two as before counts the pores' liquid again: 0.5 m3 more in cell 1, 0.667 in cell 2.
    DepositParticles sum = liquid;
    for (std::size_t k = 0; k < solid.position.size(); ++k)
        sum.position.push_back(solid.position[k]), sum.volume.push_back(bulk * solid.volume[k]);
    sum.position.push_back(before.position[0]), sum.volume.push_back(-bulk * before.volume[0]);
    CHECK(depositFromParticles(dem, sum).volume - d.volume == Approx(0.5 + bulk - 1.0));
}

TEST_CASE("a box of deposit straddling two zones splits by area", "[analysis][deposit]") {
    // Uniform 0.5 m thick box over x 10..30, y 10..20; zones meet at x = 16.
    const Heightfield dem = flatDem(40);
    DepositParticles p;
    const double d = 0.5;
    for (double x = 10 + d / 2; x < 30; x += d)
        for (double y = 10 + d / 2; y < 20; y += d) {
            p.position.push_back({x, y});
            p.volume.push_back(0.5 * d * d);
        }
    const Deposit dep = depositFromParticles(dem, p);
    const Zone west = polygonZone("west", {{0, 0}, {16, 0}, {16, 40}, {0, 40}});
    const Zone east = polygonZone("east", {{16, 0}, {40, 0}, {40, 40}, {16, 40}});
    const double vw = volumeInZone(dep, west), ve = volumeInZone(dep, east);
    std::cout << "box split: west " << vw << " m3 (exact 30), east " << ve << " m3 (exact 70)\n";
    CHECK(vw == Approx(0.5 * 6 * 10).epsilon(1e-6));
    CHECK(ve == Approx(0.5 * 14 * 10).epsilon(1e-6));
    CHECK(vw + ve == Approx(dep.volume).epsilon(1e-6));
    CHECK(dep.maxDepth == Approx(0.5).epsilon(1e-6));
    Zone point;
    point.kind = GeometryKind::Point;
    CHECK_THROWS_AS(volumeInZone(dep, point), std::invalid_argument);
}

TEST_CASE("a monitor whose grains are removed by a known depth reports that erosion", "[analysis][erosion]") {
    // Packed layers of 0.5 m grains (radius 0.25), tops of layer k at 100 + 0.5 (k + 1).
    const double r = 0.25;
    auto bed = [&](int layers) {
        Spheres s;
        for (int k = 0; k < layers; ++k)
            for (double x = -3; x <= 3; x += 2 * r)
                for (double y = -3; y <= 3; y += 2 * r) {
                    s.centre.push_back({x, y, 100 + r + 2 * r * k});
                    s.radius.push_back(r);
                }
        return s;
    };
    const Spheres before = bed(6), after = bed(2);
    const double initial = *surfaceElevation(before, {0, 0}, 1.5);
    CHECK(initial == Approx(103.0));
    Spheres slurry;
    slurry.centre = {{0.2, 0.1, 102.6}, {-0.4, 0.3, 102.4}, {0.0, -0.5, 102.8}};
    slurry.radius = {0, 0, 0};
    const MonitorSample m = monitorSample(12.0, after, slurry, {0, 0}, 1.5, initial, 100.0);
    CHECK(m.erosionDepth == Approx(2.0));  // four layers of 0.5 m gone
    CHECK(m.flowDepth == Approx(102.6 - 101.0));
    const MonitorSample gone = monitorSample(20.0, Spheres{}, Spheres{}, {0, 0}, 1.5, initial, 100.0);
    CHECK_FALSE(gone.bed);
    CHECK(gone.erosionDepth == Approx(3.0));
    CHECK(gone.flowDepth == 0);
}

TEST_CASE("Takahashi concentration against hand values", "[analysis][takahashi]") {
    const TakahashiParams p;  // rho_w 1000, sigma 2650, phi 31 degrees
    // tan(theta) 0.2: C = 0.2 / (1.65 (0.6009 - 0.2)) = 0.302 (the hand value).
    CHECK(equilibriumConcentration(0.2, p) == Approx(0.302).margin(0.0005));
    // Steeper than tan(phi) or above 0.9 C* = 0.54: the cap.
    CHECK(equilibriumConcentration(0.7, p) == Approx(0.54));
    CHECK(equilibriumConcentration(0.4, p) == Approx(0.54));  // formula gives 1.20
    CHECK(equilibriumConcentration(0.0, p) == 0);
    CHECK(equilibriumConcentration(-0.1, p) == 0);
    TakahashiParams bad = p;
    bad.grainDensity = 900;
    CHECK_THROWS_WITH(equilibriumConcentration(0.2, bad), Catch::Contains("grain density"));

    const Inversion inv = invert({{"intercept", 35.0 / 150, 1000.0}, {"deposition", 20.0 / 118, 2000.0}}, p);
    const double ci = 35.0 / 150 / (1.65 * (std::tan(31 * M_PI / 180) - 35.0 / 150));
    const double cd = 20.0 / 118 / (1.65 * (std::tan(31 * M_PI / 180) - 20.0 / 118));
    CHECK(inv.zones[0].concentration == Approx(ci));
    CHECK(inv.entrainedSolidVolume == Approx(ci * 1000 + cd * 2000));
}

TEST_CASE("a front moving at a known speed is tracked along a bent thalweg", "[analysis][front]") {
    // L-shaped thalweg: 100 m east, then 100 m north. Particles fill 20 m behind a front
    // at s(t) = 5 + 4 t + 0.5 t^2 (velocity 4 + t).
    const Thalweg thalweg({{0, 0}, {100, 0}, {100, 100}});
    CHECK(thalweg.length() == Approx(200));
    std::vector<double> times, fronts;
    for (double t = 0; t <= 12; t += 0.5) {
        const double s = 5 + 4 * t + 0.5 * t * t;
        std::vector<Vec2> pos;
        for (double back = 0; back <= 20; back += 0.05) {
            const double sb = s - back;  // a little off the line, to its right
            pos.push_back(thalweg.at(sb) + (sb < 100 ? Vec2{0, -0.3} : Vec2{0.3, 0}));
        }
        pos.push_back(thalweg.at(s + 30) + Vec2{-40, 60});  // a splash far from the line, ignored
        FrontOptions o;
        o.leadFraction = 0;
        o.maxOffset = 5;
        times.push_back(t);
        fronts.push_back(frontChainage(thalweg, pos, o));
    }
    const auto h = frontHistory(times, fronts);
    double worst = 0;
    for (std::size_t i = 1; i + 1 < h.size(); ++i) worst = std::max(worst, std::abs(h[i].velocity - (4 + h[i].time)));
    std::cout << "front: worst velocity error " << worst << " m/s at interior samples\n";
    CHECK(worst < 1e-9);  // central differences are exact for a quadratic
    const Peak peak = peakOf(times, [&] {
        std::vector<double> v;
        for (const auto& s : h) v.push_back(s.velocity);
        return v;
    }());
    CHECK(peak.time == Approx(12.0));
    CHECK_THROWS_AS(frontHistory({0, 1, 1}, {0, 1, 2}), std::invalid_argument);
}

TEST_CASE("the deposit map frames the zones and the deposit with a 40 m margin", "[analysis][deposit]") {
    const Heightfield dem = flatDem(400);
    Heightfield depth = dem;
    for (float& v : depth.values()) v = 0;
    for (int i = 300; i < 310; ++i) depth.at(i, 50) = 0.5f;  // x 300..310, y 349..350
    ZoneSet zones;
    zones.zones.push_back(polygonZone("a", {{100, 100}, {200, 100}, {200, 200}, {100, 200}}));
    Zone mp;
    mp.name = "mp";
    mp.role = ZoneRole::Monitor;
    mp.kind = GeometryKind::Point;
    mp.point = {390, 10};  // monitors do not widen the frame
    zones.zones.push_back(mp);
    DepositMapInput in{&dem, &depth, &zones, "t", "s"};
    const draw::MapLayout l = depositMapLayout(in);
    CHECK(l.world.xmin == Approx(60));
    CHECK(l.world.ymin == Approx(60));
    CHECK(l.world.xmax == Approx(309.5 + 40));
    CHECK(l.world.ymax == Approx(349.5 + 40));
    CHECK(std::max(l.mapWidth / 1100, l.mapHeight / 1200) == Approx(1));  // fills the width or the height
}

TEST_CASE("erosion stabilises from the first sample after which it stays within the tolerance", "[analysis][erosion]") {
    const std::vector<double> t = {0, 1, 2, 3, 4, 5};
    CHECK(*stabilisationTime(t, {0, 0.5, 0.98, 1.02, 1.0, 1.01}, 0.05) == 2.0);
    CHECK_FALSE(stabilisationTime(t, {0, 0.2, 0.4, 0.6, 0.8, 1.0}, 0.05));  // still growing at the end
    CHECK(*stabilisationTime(t, {1, 1, 1, 1, 1, 1}, 0.05) == 0.0);
    CHECK_FALSE(stabilisationTime({}, {}, 0.05));
}

TEST_CASE("probes.csv is read by column name, with both namings of the wall forces", "[analysis][probes]") {
    test::ScratchDir dir("probes");
    std::ofstream(dir / "p.csv") << "time_s,dt_criterion,dam_fx_N,dam_fy_N,dam_fz_N,hut_slurry_fx_N,hut_slurry_fy_N,"
                                    "hut_slurry_fz_N,hut_debris_fx_N,hut_debris_fy_N,hut_debris_fz_N\n"
                                    "0,cfl,1,2,3,4,5,6,7,8,9\n0.5,force,10,20,30,40,50,60,70,80,90\n";
    const ProbeTable t = ProbeTable::read(dir / "p.csv");
    CHECK(t.rows() == 2);
    CHECK(t.time() == std::vector<double>{0, 0.5});
    CHECK(std::isnan(t.column("dt_criterion")[0]));  // text reads as NaN
    CHECK(t.force("dam", ProbeTable::Phase::Slurry)->fz == std::vector<double>{3, 30});  // SPH-only naming
    CHECK_FALSE(t.force("dam", ProbeTable::Phase::Debris));
    CHECK(t.force("hut", ProbeTable::Phase::Slurry)->fx == std::vector<double>{4, 40});
    CHECK(t.force("hut", ProbeTable::Phase::Debris)->fy == std::vector<double>{8, 80});
    CHECK_THROWS_WITH(t.column("nope"), Catch::Contains("p.csv: no column 'nope'"));

    std::ofstream(dir / "bad.csv") << "time_s,a\n0,1\n1\n";
    CHECK_THROWS_WITH(ProbeTable::read(dir / "bad.csv"), Catch::Contains("bad.csv: line 3 has 1 cells, the header 2"));
    CHECK_THROWS_AS(ProbeTable::read(dir / "missing.csv"), InputError);
}
