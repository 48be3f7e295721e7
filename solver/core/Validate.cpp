#include "solver/core/Validate.hpp"

#include <fmt/format.h>

namespace sabo::solver::detail {

void invariantFailed(const std::string& where, const char* condition, double value) {
    throw InputError(fmt::format("{}: expected {} (got {})", where, condition, value));
}

}  // namespace sabo::solver::detail
