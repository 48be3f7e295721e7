#include "solver/core/Kernel.hpp"

#include <stdexcept>
#include <string>

namespace sabo::solver {

namespace {
double normalisation(KernelType type, int dim, double h) {
    using std::numbers::pi;
    if (type == KernelType::CubicSpline) {
        switch (dim) {
            case 1: return 2.0 / (3.0 * h);
            case 2: return 10.0 / (7.0 * pi * h * h);
            default: return 1.0 / (pi * h * h * h);
        }
    }
    switch (dim) {
        case 1: return 5.0 / (8.0 * h);
        case 2: return 7.0 / (4.0 * pi * h * h);
        default: return 21.0 / (16.0 * pi * h * h * h);
    }
}
}  // namespace

Kernel::Kernel(KernelType type, int dim, double h) : type_(type), dim_(dim), h_(h) {
    if (dim < 1 || dim > 3)
        throw std::invalid_argument("Kernel: dimension must be 1, 2 or 3 (got " + std::to_string(dim) + ")");
    if (!(h > 0.0))
        throw std::invalid_argument("Kernel: smoothing length h must be > 0 (got " + std::to_string(h) + ")");
    invH_ = 1.0 / h;
    norm_ = normalisation(type, dim, h);
}

}  // namespace sabo::solver
