#pragma once
// A coordinate reference system as a plain value (its WKT), so that code outside
// terrain/gdal never needs GDAL headers. Axis order is always x = easting /
// longitude, y = northing / latitude (GIS order), whatever the authority says.
#include <optional>
#include <string>
#include <vector>

namespace sabo {

class Crs {
public:
    Crs() = default;
    // "EPSG:32652", a WKT string, a PROJ string or anything OGR's SetFromUserInput takes.
    // Throws InputError naming `context` when it is not a CRS.
    static Crs fromUserInput(const std::string& text, const std::string& context = "CRS");
    static Crs fromWkt(const std::string& wkt);
    // The UTM zone (WGS 84) that contains the given longitude/latitude.
    static Crs utmFor(double lon, double lat);

    bool empty() const { return wkt_.empty(); }
    const std::string& wkt() const { return wkt_; }
    std::string name() const;            // "WGS 84 / UTM zone 52N"
    std::optional<int> epsg() const;     // authority code when known
    std::string label() const;           // "EPSG:32652" or the name
    bool isGeographic() const;
    bool isProjected() const;
    bool sameAs(const Crs& other) const; // same datum, projection and units

private:
    std::string wkt_;
};

// Transforms coordinates between two CRSs (pimpl over OGRCoordinateTransformation).
class CrsTransform {
public:
    CrsTransform(const Crs& from, const Crs& to);
    ~CrsTransform();
    CrsTransform(CrsTransform&&) noexcept;
    CrsTransform& operator=(CrsTransform&&) noexcept;
    // In place; throws InputError if a point cannot be transformed.
    void apply(std::vector<double>& x, std::vector<double>& y) const;
    void apply(double& x, double& y) const;

private:
    struct Impl;
    Impl* impl_ = nullptr;
};

}  // namespace sabo
