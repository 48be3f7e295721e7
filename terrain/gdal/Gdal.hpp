#pragma once
// The only place that includes GDAL/OGR headers for the rest of terrain/:
// RAII owners for datasets, spatial references and transformations, and a CPL
// error hook that routes GDAL's messages into spdlog and lets us throw with
// GDAL's own reason attached.
#include <gdal_priv.h>
#include <ogr_spatialref.h>
#include <ogrsf_frmts.h>

#include <memory>
#include <string>

namespace sabo::gdal {

// Registers all drivers and installs the error hook; safe to call many times.
void ensureRegistered();

// The last error GDAL reported on this thread ("" if none), and clears it.
std::string takeLastError();

struct DatasetCloser {
    void operator()(GDALDataset* ds) const { if (ds) GDALClose(GDALDataset::ToHandle(ds)); }
};
using DatasetPtr = std::unique_ptr<GDALDataset, DatasetCloser>;

// Opens `path` for reading; throws InputError "<path>: cannot open as <what>: <reason>".
DatasetPtr openRaster(const std::string& path);
DatasetPtr openVector(const std::string& path);
// Creates a dataset with the named driver ("GTiff", "GPKG"); throws on failure.
DatasetPtr create(const std::string& driver, const std::string& path, int nx, int ny,
                  int bands, GDALDataType type, char** options = nullptr);
DatasetPtr createVector(const std::string& driver, const std::string& path);

// OGRSpatialReference with GIS axis order (x = easting/longitude).
OGRSpatialReference spatialRef(const std::string& wkt);

struct TransformDeleter {
    void operator()(OGRCoordinateTransformation* t) const {
        OGRCoordinateTransformation::DestroyCT(t);
    }
};
using TransformPtr = std::unique_ptr<OGRCoordinateTransformation, TransformDeleter>;

// Owns a CSL string list (char**), as GDAL option arguments.
class StringList {
public:
    StringList() = default;
    ~StringList() { CSLDestroy(list_); }
    StringList(const StringList&) = delete;
    StringList& operator=(const StringList&) = delete;
    StringList& set(const std::string& key, const std::string& value) {
        list_ = CSLSetNameValue(list_, key.c_str(), value.c_str());
        return *this;
    }
    StringList& add(const std::string& item) {
        list_ = CSLAddString(list_, item.c_str());
        return *this;
    }
    char** get() const { return list_; }

private:
    char** list_ = nullptr;
};

}  // namespace sabo::gdal
