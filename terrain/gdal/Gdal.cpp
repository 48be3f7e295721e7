#include "terrain/gdal/Gdal.hpp"

#include "core/Error.hpp"

#include <cpl_error.h>
#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <mutex>

namespace sabo::gdal {
namespace {

thread_local std::string g_lastError;

void CPL_STDCALL errorHook(CPLErr level, CPLErrorNum, const char* message) {
    if (level >= CE_Failure) {
        g_lastError = message ? message : "";
        spdlog::debug("GDAL: {}", g_lastError);
    } else if (level == CE_Warning) {
        spdlog::debug("GDAL warning: {}", message ? message : "");
    }
}

}  // namespace

void ensureRegistered() {
    static std::once_flag once;
    std::call_once(once, [] {
        GDALAllRegister();
        CPLSetErrorHandler(errorHook);
        // Geographic CRSs keep longitude first wherever we create them.
        CPLSetConfigOption("OSR_DEFAULT_AXIS_MAPPING_STRATEGY", "TRADITIONAL_GIS_ORDER");
    });
}

std::string takeLastError() {
    std::string msg = std::move(g_lastError);
    g_lastError.clear();
    if (msg.empty()) msg = CPLGetLastErrorMsg();
    CPLErrorReset();
    return msg.empty() ? "unknown GDAL error" : msg;
}

static DatasetPtr openAs(const std::string& path, unsigned flags, const char* what) {
    ensureRegistered();
    GDALDataset* ds = GDALDataset::Open(path.c_str(), flags | GDAL_OF_VERBOSE_ERROR);
    if (!ds) throw InputError(fmt::format("{}: cannot open as {}: {}", path, what, takeLastError()));
    return DatasetPtr(ds);
}

DatasetPtr openRaster(const std::string& path) { return openAs(path, GDAL_OF_RASTER, "a raster"); }
DatasetPtr openVector(const std::string& path) {
    return openAs(path, GDAL_OF_VECTOR, "a vector layer");
}

DatasetPtr create(const std::string& driverName, const std::string& path, int nx, int ny,
                  int bands, GDALDataType type, char** options) {
    ensureRegistered();
    GDALDriver* driver = GetGDALDriverManager()->GetDriverByName(driverName.c_str());
    if (!driver) throw std::runtime_error("GDAL driver " + driverName + " is not available");
    GDALDataset* ds = driver->Create(path.c_str(), nx, ny, bands, type, options);
    if (!ds) throw std::runtime_error(fmt::format("{}: cannot create {} file: {}", path,
                                                  driverName, takeLastError()));
    return DatasetPtr(ds);
}

DatasetPtr createVector(const std::string& driverName, const std::string& path) {
    return create(driverName, path, 0, 0, 0, GDT_Unknown, nullptr);
}

OGRSpatialReference spatialRef(const std::string& wkt) {
    ensureRegistered();
    OGRSpatialReference srs;
    if (srs.importFromWkt(wkt.c_str()) != OGRERR_NONE)
        throw InputError("not a valid CRS definition: " + wkt.substr(0, 80));
    srs.SetAxisMappingStrategy(OAMS_TRADITIONAL_GIS_ORDER);
    return srs;
}

}  // namespace sabo::gdal
