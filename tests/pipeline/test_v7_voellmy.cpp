// V7 (docs/validation.md): a Voellmy bed (docs/physics.md 5b, solver/walls/BasalLaw.hpp)
// through `pipeline simulate` on the shipped case files data/validation/voellmy/, each at
// L0 = h/4 and h/8 (--set simulate.particle_spacing): the law acts as a stress on the bed
// area, so both resolutions must meet the reference.
//   incline.toml: a layer h deep on a 35 degree bed; its speed against
//     u(t) = u_t tanh(t / tau), u_t = sqrt(xi h (sin theta - mu cos theta)), tau = u_t / (g a),
//     measured as the mean speed of the middle 30 % of the layer (by x), at the last
//     snapshot (2 s, u = 0.993 u_t): within 5 % of u_t and of u(t).
//   runout.toml: a block entering a flat bed at U0; its centre of mass travels
//     s = (xi h / 2 g) ln(1 + U0^2 / (mu xi h)) before it stops: within 10 %.
// With SABO_VALIDATION_OUT=DIR the histories go to DIR/v7_incline_L<n>.csv and
// DIR/v7_runout_L<n>.csv (n = h / L0), which scripts/v7-voellmy plots.
#include <catch2/catch.hpp>

#include <fstream>
#include <cmath>
#include <fmt/format.h>
#include <iostream>

#include "LayerMeasures.hpp"
#include "PipelineRun.hpp"
#include "TestSupport.hpp"

using namespace sabo;
using namespace sabo::test::run;
using namespace sabo::test::layer;
namespace fs = std::filesystem;

namespace {

constexpr double g = 9.81, mu = 0.2, h = 0.1;  // the case files' values

double centreX(const solver::Particles& P) {
    double mx = 0, m = 0;
    for (std::size_t i = 0; i < P.size(); ++i) mx += P.m[i] * P.x[i].x(), m += P.m[i];
    return mx / m;
}

}  // namespace

TEST_CASE("V7: Voellmy layer on an incline -- terminal speed at two resolutions", "[validation][V7]") {
    test::ScratchDir dir("v7i");
    const fs::path file = test::sourceDir() / "data/validation/voellmy/incline.toml";
    const double xi = 200.0, theta = 35.0 * M_PI / 180.0, a = std::sin(theta) - mu * std::cos(theta);
    const double ut = std::sqrt(xi * h * a), tau = ut / (g * a);
    for (const double layers : {4.0, 8.0}) {
        const auto all = runAt(file, dir / fmt::format("L{}", layers), h / layers);
        const auto& last = all.back();
        const Middle mid = middle(last);
        const double u = mid.speed, expected = ut * std::tanh(last.time / tau);
        const double errTerminal = u / ut - 1, errCurve = u / expected - 1;
        std::cout << fmt::format("V7 incline, L0 = h/{}: speed {:.3f} m/s at t = {:.2f} s; u(t) {:.3f} m/s ({:+.1f} %), "
                                 "terminal u_t {:.3f} m/s ({:+.1f} %)\n",
                                 layers, u, last.time, expected, 100 * errCurve, ut, 100 * errTerminal);
        std::ofstream csv = table(fmt::format("v7_incline_L{}.csv", layers), "time_s,speed_m_s,reference_m_s,middle_depth_m");
        for (const auto& s : all) {
            csv << fmt::format("{:.4f},{:.5f},{:.5f},{:.5f}\n", s.time, middle(s).speed, ut * std::tanh(s.time / tau),
                               middle(s).depth);
            if (s.time > 0)
                std::cout << fmt::format("  t {:.2f} s: {:.3f} m/s (u(t) {:.3f}), middle depth {:.4f} m, length {:.3f} m\n",
                                         s.time, middle(s).speed, ut * std::tanh(s.time / tau), middle(s).depth,
                                         middle(s).length);
        }
        CHECK(std::abs(errTerminal) < 0.05);
        CHECK(std::abs(errCurve) < 0.05);
    }
}

TEST_CASE("V7: Voellmy block on a flat plane -- runout at two resolutions", "[validation][V7]") {
    test::ScratchDir dir("v7r");
    const fs::path file = test::sourceDir() / "data/validation/voellmy/runout.toml";
    const double xi = 500.0, U0 = 4.0, s = xi * h / (2 * g) * std::log(1 + U0 * U0 / (mu * xi * h));
    for (const double layers : {4.0, 8.0}) {
        const auto all = runAt(file, dir / fmt::format("L{}", layers), h / layers);
        const double travel = centreX(all.back().particles) - centreX(all.front().particles);
        // du/dt = -A - B u^2: x(t) = ln(cos(phi0 - sqrt(A B) t) / cos(phi0)) / B until it stops.
        const double A = g * mu, B = g / (xi * h), phi0 = std::atan(U0 * std::sqrt(B / A));
        std::ofstream csv = table(fmt::format("v7_runout_L{}.csv", layers), "time_s,travel_m,reference_m");
        for (const auto& snap : all) {
            const double t = std::min(snap.time, phi0 / std::sqrt(A * B));
            csv << fmt::format("{:.4f},{:.5f},{:.5f}\n", snap.time, centreX(snap.particles) - centreX(all.front().particles),
                               std::log(std::cos(phi0 - std::sqrt(A * B) * t) / std::cos(phi0)) / B);
        }
        const double before = centreX(all[all.size() - 3].particles) - centreX(all.front().particles);
        const double err = travel / s - 1;
        std::cout << fmt::format("V7 runout, L0 = h/{}: travel {:.3f} m against {:.3f} m ({:+.1f} %); {:.4f} m in the "
                                 "last {:.2f} s\n",
                                 layers, travel, s, 100 * err, travel - before,
                                 all.back().time - all[all.size() - 3].time);
        CHECK(std::abs(err) < 0.10);
        CHECK(std::abs(travel - before) < 0.01 * s);  // at rest
    }
}
