#include "mesh/Gmsh.hpp"

#include <omp.h>

#include <gmsh.h>

#include <exception>

namespace sabo::mesh {
namespace {

// gmsh is one process-wide library state; these two statics mirror that fact
// (which sessions are open, on which thread) rather than add state of our own.
std::recursive_mutex& gmshMutex() {
    static std::recursive_mutex m;
    return m;
}
int& sessionDepth() {  // guarded by gmshMutex()
    static int depth = 0;
    return depth;
}
int& modelCounter() {  // guarded by gmshMutex(); makes model names unique
    static int counter = 0;
    return counter;
}

std::string lastGmshError() {
    try {
        std::string e;
        gmsh::logger::getLastError(e);
        return e;
    } catch (...) {
        return {};
    }
}

}  // namespace

GmshSession::GmshSession(bool verbose) : lock_(gmshMutex()) {
    if (sessionDepth() == 0) {
        // gmsh applies General.NumThreads through omp_set_num_threads, which would leave
        // the rest of the process (interpolation, the solver) on one thread.
        ompThreads_ = omp_get_max_threads();
        gmshCall("initialize", [&] {
            gmsh::initialize(0, nullptr, /*readConfigFiles=*/false);
            gmsh::option::setNumber("General.Terminal", verbose ? 1 : 0);
            // Single-threaded meshing keeps node and element numbering reproducible.
            gmsh::option::setNumber("General.NumThreads", 1);
            gmsh::option::setNumber("Mesh.MaxNumThreads1D", 1);
            gmsh::option::setNumber("Mesh.MaxNumThreads2D", 1);
            gmsh::option::setNumber("Mesh.MaxNumThreads3D", 1);
        });
        omp_set_num_threads(ompThreads_);
        outermost_ = true;
    }
    ++sessionDepth();
}

GmshSession::~GmshSession() {
    --sessionDepth();
    if (outermost_) {
        try {
            gmsh::finalize();
        } catch (...) {  // a destructor must not throw; nothing useful to do
        }
        omp_set_num_threads(ompThreads_);
    }
}

void rethrowGmshError(const std::string& context) {
    const std::string where = "gmsh: " + context + ": ";
    try {
        throw;
    } catch (const std::string& s) {
        throw std::runtime_error(where + s);
    } catch (const char* s) {
        throw std::runtime_error(where + s);
    } catch (int code) {
        const std::string last = lastGmshError();
        throw std::runtime_error(where + (last.empty() ? "error code " + std::to_string(code) : last));
    } catch (...) {
        const std::string last = lastGmshError();
        throw std::runtime_error(where + (last.empty() ? "unknown error" : last));
    }
}

GmshModel::GmshModel(const std::string& name) {
    gmshCall("create model '" + name + "'", [&] {
        gmsh::model::getCurrent(previous_);
        name_ = name + "#" + std::to_string(++modelCounter());
        gmsh::model::add(name_);
    });
}

GmshModel::~GmshModel() {
    try {
        gmsh::model::setCurrent(name_);
        gmsh::model::remove();
        if (!previous_.empty()) gmsh::model::setCurrent(previous_);
    } catch (...) {  // a destructor must not throw
    }
}

}  // namespace sabo::mesh
