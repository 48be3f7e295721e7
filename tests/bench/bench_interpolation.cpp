// bench_interpolation: speed and accuracy of scattered-point interpolation on the
// Yohutagawa points, beside GDAL's own Delaunay linear gridder (GDALGridCreate, GGA_Linear).
//
//   build/tests/bench/bench_interpolation [points.xyz] [EPSG]
//
// 1. read and clean the points; 2. triangulate; 3. grid each method at 1 m and 0.5 m over the
// hull box (cells/s); 4. leave-out check (5 %, seed 1) per method; 5. the same grids and the
// same withheld points with GDAL, and how far GDAL's TIN is from ours.
#include "terrain/Interpolate.hpp"
#include "terrain/PointCloud.hpp"
#include "terrain/gdal/Gdal.hpp"

#include <fmt/format.h>
#include <gdal_alg.h>
#include <omp.h>

#include <chrono>
#include <cmath>
#include <limits>

using namespace sabo;

namespace {

double seconds(std::chrono::steady_clock::time_point t0) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

GDALGridLinearOptions linearOptions() {
    GDALGridLinearOptions o{};
    o.nSizeOfStructure = sizeof(o);
    o.dfRadius = 0;  // no nearest-point fill outside the triangulation: nodata, as ours
    o.dfNoDataValue = std::numeric_limits<double>::quiet_NaN();
    return o;
}

// GDAL's cell registration is also cell-centre; passing ymax as "min" makes row 0 the
// northern row (as gdal_grid does), so the result is north-up like Heightfield.
Heightfield gdalLinearGrid(const PointCloud& c, const GridSpec& g) {
    Heightfield hf(g, c.crs);
    const auto o = linearOptions();
    if (GDALGridCreate(GGA_Linear, &o, static_cast<GUInt32>(c.size()), c.x.data(), c.y.data(),
                       c.z.data(), g.xmin, g.xmax(), g.ymax, g.ymin(), g.nx, g.ny, GDT_Float32,
                       hf.values().data(), nullptr, nullptr) != CE_None)
        throw std::runtime_error("GDALGridCreate failed: " + gdal::takeLastError());
    return hf;
}

// GDAL's error at exactly the withheld points: one triangulation of the rest, then a 1 x 1
// grid centred on each withheld point.
LeaveOutResult gdalLeaveOut(const PointCloud& c, const std::vector<std::size_t>& out) {
    std::vector<bool> held(c.size(), false);
    for (auto i : out) held[i] = true;
    std::vector<double> x, y, z;
    for (std::size_t i = 0; i < c.size(); ++i)
        if (!held[i]) {
            x.push_back(c.x[i]);
            y.push_back(c.y[i]);
            z.push_back(c.z[i]);
        }
    const auto o = linearOptions();
    GDALGridContext* ctx = GDALGridContextCreate(GGA_Linear, &o, static_cast<GUInt32>(x.size()),
                                                 x.data(), y.data(), z.data(), TRUE);
    LeaveOutResult r;
    double sum2 = 0;
    for (auto i : out) {
        double v = NAN;
        GDALGridContextProcess(ctx, c.x[i] - 0.5, c.x[i] + 0.5, c.y[i] - 0.5, c.y[i] + 0.5, 1, 1,
                               GDT_Float64, &v, nullptr, nullptr);
        if (std::isnan(v)) continue;
        sum2 += (v - c.z[i]) * (v - c.z[i]);
        r.maxAbs = std::max(r.maxAbs, std::abs(v - c.z[i]));
        ++r.withheld;
    }
    GDALGridContextFree(ctx);
    r.rmse = std::sqrt(sum2 / static_cast<double>(r.withheld));
    return r;
}

}  // namespace

int main(int argc, char** argv) {
    const std::string path = argc > 1 ? argv[1] : SABO_SOURCE_DIR "/data/yohutagawa/points.xyz";
    PointReadOptions opts;
    opts.crs = argc > 2 ? argv[2] : "EPSG:32652";
    gdal::ensureRegistered();
    fmt::print("bench_interpolation: {} ({}), {} OpenMP threads, GDAL_NUM_THREADS={}\n", path,
               opts.crs, omp_get_max_threads(), CPLGetConfigOption("GDAL_NUM_THREADS", "(unset)"));

    // 1. Points.
    auto t0 = std::chrono::steady_clock::now();
    PointCloud cloud = readPoints(path, opts);
    const PointStats st = cleanPoints(cloud, opts.nodata, path);
    fmt::print("read + clean: {} points kept of {} ({} duplicates), spacing {:.2f} m, z {:.1f}..{:.1f} m, {:.3f} s\n",
               st.kept, st.read, st.duplicatesMerged, st.meanSpacing, st.zmin, st.zmax, seconds(t0));

    // 2. Triangulation (and Sibson gradient fitting).
    t0 = std::chrono::steady_clock::now();
    const SurfaceInterpolator surface(cloud);
    fmt::print("triangulate + fit gradients: {:.3f} s\n", seconds(t0));
    const BoundingBox box = surface.hullBox();
    fmt::print("hull box {:.1f} x {:.1f} m\n\n", box.width(), box.height());

    // 3. Grid evaluation.
    const std::vector<InterpolationMethod> methods{InterpolationMethod::NaturalNeighbour,
                                                   InterpolationMethod::Linear,
                                                   InterpolationMethod::SibsonC1};
    fmt::print("{:<20} {:>6} {:>10} {:>9} {:>14} {:>10}\n", "method", "cell", "cells", "time s",
               "cells/s", "valid");
    for (double cell : {1.0, 0.5}) {
        const GridSpec g = GridSpec::covering(box, cell);
        const double cells = static_cast<double>(g.nx) * g.ny;
        Heightfield ours;
        for (auto m : methods) {
            t0 = std::chrono::steady_clock::now();
            Heightfield hf = surface.grid(g, m);
            const double s = seconds(t0);
            fmt::print("{:<20} {:>6.2f} {:>10.0f} {:>9.3f} {:>14.0f} {:>10}\n", toString(m), cell,
                       cells, s, cells / s, hf.validCount());
            if (m == InterpolationMethod::Linear) ours = std::move(hf);
        }
        t0 = std::chrono::steady_clock::now();
        const Heightfield gdal = gdalLinearGrid(cloud, g);
        const double s = seconds(t0);
        fmt::print("{:<20} {:>6.2f} {:>10.0f} {:>9.3f} {:>14.0f} {:>10}\n", "gdal GGA_Linear", cell,
                   cells, s, cells / s, gdal.validCount());
        // Both are Delaunay TINs: they differ only where the triangulation is ambiguous.
        double maxDiff = 0;
        std::size_t both = 0, over1cm = 0;
        for (std::size_t k = 0; k < gdal.values().size(); ++k) {
            const float a = ours.values()[k], b = gdal.values()[k];
            if (std::isnan(a) || std::isnan(b)) continue;
            ++both;
            maxDiff = std::max(maxDiff, static_cast<double>(std::abs(a - b)));
            if (std::abs(a - b) > 0.01f) ++over1cm;
        }
        fmt::print("  sabo linear vs gdal linear: {} cells valid in both, max |diff| {:.4f} m, {} cells differ > 1 cm\n\n",
                   both, maxDiff, over1cm);
    }

    // 4-5. Leave-out accuracy at the same withheld points.
    const std::vector<std::size_t> out = leaveOutSelection(cloud.size(), 0.05, 1);
    fmt::print("leave-out 5 %, seed 1 ({} points withheld):\n", out.size());
    fmt::print("{:<20} {:>9} {:>10} {:>10} {:>8}\n", "method", "evaluated", "RMSE m", "max m", "time s");
    for (auto m : methods) {
        t0 = std::chrono::steady_clock::now();
        const auto r = leaveOutCheck(cloud, 0.05, 1, m);
        fmt::print("{:<20} {:>9} {:>10.4f} {:>10.4f} {:>8.3f}\n", toString(m), r.withheld, r.rmse,
                   r.maxAbs, seconds(t0));
    }
    t0 = std::chrono::steady_clock::now();
    const auto r = gdalLeaveOut(cloud, out);
    fmt::print("{:<20} {:>9} {:>10.4f} {:>10.4f} {:>8.3f}\n", "gdal GGA_Linear", r.withheld, r.rmse,
               r.maxAbs, seconds(t0));
    return 0;
}
