// V2 (docs/validation.md): dam break on a dry bed. Surge front Z = z/a against
// T = t sqrt(2 g / a), compared with Martin & Moyce (1952, both column sizes) and
// Koshizuka & Oka (1996): RMS of the relative error over T <= 3 within 10%, in 2D and 3D.
// Weak compressibility: c0 = 10 and 20 x sqrt(2 g H) give the same front within 2%.
//
// Setup: column a x 2a, 20 particles across a (800 in 2D), h = 1.3 L0, no-slip walls
// (mirror images carry -v in the viscous terms), Monaghan alpha = 0.1 (the value of the
// stock dam-break example of DualSPHysics). Each 2D run takes ~5 s, the 3D run ~12 s.
#include <catch2/catch.hpp>
#include <iostream>

#include "SphCaseSupport.hpp"

using namespace sabo;

namespace {
constexpr double inch = 0.0254, tMax = 3.0;

struct FrontHistory {
    std::vector<double> T, Z;
};

// Runs a 2D dam break of column width a to T = tMax (+ margin), recording the front.
FrontHistory runFront2D(double a, double c0Factor, double alpha, std::size_t* particles = nullptr) {
    test::DamBreak2D d(a, 2.0, 6.0 * a, 20, c0Factor, true, alpha);
    FrontHistory f;
    while (d.solver.time() * d.timeScale() < tMax + 0.1) {
        d.solver.step();
        f.T.push_back(d.solver.time() * d.timeScale());
        f.Z.push_back(d.front());
    }
    if (particles) *particles = d.solver.particles().size();
    return f;
}
}  // namespace

TEST_CASE("V2 2D dam break front against Martin & Moyce and Koshizuka & Oka", "[validation][V2]") {
    struct Case {
        const char* name;
        double a;
        const char* data;
    };
    const Case cases[] = {
        {"Martin & Moyce a = 2.25 in", 2.25 * inch, "data/validation/dambreak_martin_moyce/front_a2.25in.csv"},
        {"Martin & Moyce a = 1.125 in", 1.125 * inch, "data/validation/dambreak_martin_moyce/front_a1.125in.csv"},
        {"Koshizuka & Oka L = 0.146 m", 0.146, "data/validation/dambreak_koshizuka_oka/front.csv"},
    };
    for (const Case& c : cases) {
        std::size_t n = 0;
        const FrontHistory f = runFront2D(c.a, 10.0, 0.1, &n);
        const double rms = test::frontRmsError(f.T, f.Z, test::readCurve(c.data), tMax);
        std::cout << "V2 2D dam break (" << n << " particles), " << c.name << ": RMS front error over T <= 3 = "
                  << 100 * rms << " %\n";
        CHECK(rms < 0.10);
    }
}

TEST_CASE("V2 weak compressibility: c0 = 10 and 20 x the velocity scale give the same front", "[validation][V2]") {
    // Monaghan's viscosity scales with c (nu_AV = alpha c h / 8 in 2D), so alpha c0 is held
    // fixed: the comparison then isolates the compressibility of the EOS.
    const double a = 2.25 * inch;
    const FrontHistory slow = runFront2D(a, 10.0, 0.1), fast = runFront2D(a, 20.0, 0.05);
    double worst = 0;
    for (double T = 0.25; T <= tMax; T += 0.25) {
        test::Curve at{{T}, {0.0}};
        // The front of the stiffer run at T, used as "reference" for the softer run.
        const auto k = std::size_t(std::lower_bound(fast.T.begin(), fast.T.end(), T) - fast.T.begin());
        at.Z[0] = fast.Z[k - 1] + (T - fast.T[k - 1]) / (fast.T[k] - fast.T[k - 1]) * (fast.Z[k] - fast.Z[k - 1]);
        worst = std::max(worst, test::frontRmsError(slow.T, slow.Z, at, tMax));
    }
    std::cout << "V2 weak compressibility: max front difference c0 = 10 vs 20 x sqrt(2 g H) over T <= 3: "
              << 100 * worst << " %\n";
    CHECK(worst < 0.02);
}

TEST_CASE("V2 3D dam break front against Martin & Moyce and Koshizuka & Oka", "[validation][V2]") {
    // Column a x a/2 x 2a, 10 particles across a (1,000 particles) in a no-slip tank 4a long.
    const double a = 2.25 * inch;
    test::DamBreak3D d(a, 2.0, 4.0 * a, 0.5 * a, 10, 10.0, true, 0.1);
    const double mass0 = test::totalMass(d.solver.particles());
    FrontHistory f;
    bool escaped = false;
    while (d.solver.time() * d.timeScale() < tMax + 0.05) {
        d.solver.step();
        f.T.push_back(d.solver.time() * d.timeScale());
        f.Z.push_back(d.front());
        for (const auto& x : d.solver.particles().x)
            escaped |= x.x() < 0 || x.x() > 4.0 * a || x.y() < 0 || x.y() > 0.5 * a || x.z() < 0;
    }
    const double mm = test::frontRmsError(f.T, f.Z, test::readCurve("data/validation/dambreak_martin_moyce/front_a2.25in.csv"), tMax);
    const double ko = test::frontRmsError(f.T, f.Z, test::readCurve("data/validation/dambreak_koshizuka_oka/front.csv"), tMax);
    std::cout << "V2 3D dam break (" << d.solver.particles().size() << " particles, " << d.solver.stepCount()
              << " steps): RMS front error over T <= 3: Martin & Moyce 2.25 in " << 100 * mm << " %, Koshizuka & Oka "
              << 100 * ko << " %\n";
    CHECK(mm < 0.10);
    CHECK(ko < 0.10);
    CHECK(test::totalMass(d.solver.particles()) == mass0);
    CHECK_FALSE(escaped);
}
