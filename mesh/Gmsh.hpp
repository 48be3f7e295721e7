#pragma once
// Thin RAII layer over the gmsh C++ API (docs/architecture.md rule 6). gmsh
// keeps one process-wide state, so:
//  - GmshSession initialises gmsh on first use and finalises it when the last
//    session on the stack ends; sessions nest (a stage may hold one while the
//    mesh functions open their own), and they hold a process-wide lock, so two
//    threads never drive gmsh at once;
//  - GmshModel gives each operation a fresh, named model that is removed again
//    at scope exit, so operations never see each other's entities.
// gmsh 4.8 reports errors by throwing std::string (with General.AbortOnError
// 2, its API default); gmshCall turns that into std::runtime_error with context.
// gmsh.h itself is included only by the mesh/*.cpp files that call gmsh.
#include <mutex>
#include <stdexcept>
#include <string>
#include <utility>

namespace sabo::mesh {

class GmshSession {
public:
    // verbose = true prints gmsh's own log to the terminal (General.Terminal 1).
    explicit GmshSession(bool verbose = false);
    ~GmshSession();
    GmshSession(const GmshSession&) = delete;
    GmshSession& operator=(const GmshSession&) = delete;

private:
    std::unique_lock<std::recursive_mutex> lock_;
    bool outermost_ = false;
    int ompThreads_ = 1;  // the process's OpenMP thread count, restored after gmsh calls
};

// Rethrows whatever gmsh threw from inside a catch block as
// std::runtime_error("gmsh: <context>: <gmsh message>").
[[noreturn]] void rethrowGmshError(const std::string& context);

// Runs f() and converts gmsh failures (std::string, int, const char*) into
// std::runtime_error naming `context`. sabo::InputError and other
// std::exceptions pass through untouched.
template <class F>
decltype(auto) gmshCall(const std::string& context, F&& f) {
    try {
        return std::forward<F>(f)();
    } catch (const std::exception&) {
        throw;
    } catch (...) {
        rethrowGmshError(context);
    }
}

// A fresh current model named `name` for the lifetime of the object; the model
// that was current before becomes current again afterwards. Requires a session.
class GmshModel {
public:
    explicit GmshModel(const std::string& name);
    ~GmshModel();
    GmshModel(const GmshModel&) = delete;
    GmshModel& operator=(const GmshModel&) = delete;
    const std::string& name() const { return name_; }

private:
    std::string name_;
    std::string previous_;
};

}  // namespace sabo::mesh
