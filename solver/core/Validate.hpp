#pragma once
// Range checks that throw sabo::InputError "<where>: <key> must be <rule> (got <value>)".
#include <string>

#include "core/Error.hpp"

namespace sabo::solver::detail {

[[noreturn]] void rangeError(const std::string& where, const char* key, const char* rule, double value);

inline void requireGreater(const std::string& where, const char* key, double v, double lo, const char* rule) {
    if (!(v > lo)) rangeError(where, key, rule, v);
}
inline void requireAtLeast(const std::string& where, const char* key, double v, double lo, const char* rule) {
    if (!(v >= lo)) rangeError(where, key, rule, v);
}
inline void requireAtMost(const std::string& where, const char* key, double v, double hi, const char* rule) {
    if (!(v <= hi)) rangeError(where, key, rule, v);
}

// v in the closed range [lo, hi].
void requireInRange(const std::string& where, const char* key, double v, double lo, double hi);

}  // namespace sabo::solver::detail
