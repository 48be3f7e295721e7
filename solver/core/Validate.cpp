#include "solver/core/Validate.hpp"

#include <fmt/format.h>

namespace sabo::solver::detail {

void rangeError(const std::string& where, const char* key, const char* rule, double value) {
    throw InputError(fmt::format("{}: {} must be {} (got {})", where, key, rule, value));
}

void requireInRange(const std::string& where, const char* key, double v, double lo, double hi) {
    if (!(v >= lo && v <= hi)) throw InputError(fmt::format("{}: {} must be in [{}, {}] (got {})", where, key, lo, hi, v));
}

}  // namespace sabo::solver::detail
