#include "terrain/Crs.hpp"

#include "core/Error.hpp"
#include "terrain/gdal/Gdal.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

namespace sabo {

Crs Crs::fromUserInput(const std::string& text, const std::string& context) {
    gdal::ensureRegistered();
    OGRSpatialReference srs;
    if (text.empty() || srs.SetFromUserInput(text.c_str()) != OGRERR_NONE)
        throw InputError(fmt::format("{}: '{}' is not a known CRS (expected e.g. 'EPSG:32652' or WKT)",
                                     context, text));
    char* wkt = nullptr;
    const char* opts[] = {"FORMAT=WKT2_2018", nullptr};
    srs.exportToWkt(&wkt, opts);
    Crs crs;
    crs.wkt_ = wkt ? wkt : "";
    CPLFree(wkt);
    return crs;
}

Crs Crs::fromWkt(const std::string& wkt) {
    Crs crs;
    crs.wkt_ = wkt;
    return crs;
}

Crs Crs::utmFor(double lon, double lat) {
    int zone = static_cast<int>(std::floor((lon + 180.0) / 6.0)) + 1;
    zone = std::clamp(zone, 1, 60);
    int code = (lat >= 0 ? 32600 : 32700) + zone;
    return fromUserInput(fmt::format("EPSG:{}", code));
}

std::string Crs::name() const {
    if (empty()) return "(none)";
    auto srs = gdal::spatialRef(wkt_);
    const char* n = srs.GetName();
    return n ? n : "(unnamed)";
}

std::optional<int> Crs::epsg() const {
    if (empty()) return std::nullopt;
    auto srs = gdal::spatialRef(wkt_);
    srs.AutoIdentifyEPSG();
    const char* auth = srs.GetAuthorityName(nullptr);
    const char* code = srs.GetAuthorityCode(nullptr);
    if (auth && code && std::string(auth) == "EPSG") return std::stoi(code);
    return std::nullopt;
}

std::string Crs::label() const {
    auto code = epsg();
    return code ? fmt::format("EPSG:{}", *code) : name();
}

bool Crs::isGeographic() const { return !empty() && gdal::spatialRef(wkt_).IsGeographic(); }
bool Crs::isProjected() const { return !empty() && gdal::spatialRef(wkt_).IsProjected(); }

bool Crs::sameAs(const Crs& other) const {
    if (empty() || other.empty()) return empty() && other.empty();
    auto a = gdal::spatialRef(wkt_);
    auto b = gdal::spatialRef(other.wkt_);
    const char* opts[] = {"IGNORE_DATA_AXIS_TO_SRS_AXIS_MAPPING=YES", "CRITERION=EQUIVALENT", nullptr};
    return a.IsSame(&b, opts);
}

struct CrsTransform::Impl {
    gdal::TransformPtr ct;
    std::string label;
};

CrsTransform::CrsTransform(const Crs& from, const Crs& to) : impl_(new Impl) {
    auto a = gdal::spatialRef(from.wkt());
    auto b = gdal::spatialRef(to.wkt());
    impl_->label = fmt::format("{} -> {}", from.label(), to.label());
    impl_->ct.reset(OGRCreateCoordinateTransformation(&a, &b));
    if (!impl_->ct) {
        std::string why = gdal::takeLastError();
        delete impl_;
        impl_ = nullptr;
        throw InputError(fmt::format("no coordinate transformation {} -> {}: {}", from.label(),
                                     to.label(), why));
    }
}

CrsTransform::~CrsTransform() { delete impl_; }
CrsTransform::CrsTransform(CrsTransform&& o) noexcept : impl_(o.impl_) { o.impl_ = nullptr; }
CrsTransform& CrsTransform::operator=(CrsTransform&& o) noexcept {
    std::swap(impl_, o.impl_);
    return *this;
}

void CrsTransform::apply(std::vector<double>& x, std::vector<double>& y) const {
    if (x.empty()) return;
    std::vector<int> ok(x.size(), 0);
    impl_->ct->Transform(static_cast<int>(x.size()), x.data(), y.data(), nullptr, ok.data());
    for (std::size_t i = 0; i < ok.size(); ++i)
        if (!ok[i] || !std::isfinite(x[i]) || !std::isfinite(y[i]))
            throw InputError(fmt::format("coordinate transformation {} failed for point {}",
                                         impl_->label, i));
}

void CrsTransform::apply(double& x, double& y) const {
    std::vector<double> xs{x}, ys{y};
    apply(xs, ys);
    x = xs[0];
    y = ys[0];
}

}  // namespace sabo
