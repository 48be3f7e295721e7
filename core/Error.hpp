#pragma once
// Errors raised for bad user input. The message names what, where and what is
// expected (docs/architecture.md rule 7), e.g.
//   zones.geojson: feature 'source': volume_m3 must be > 0 (got -5)
#include <stdexcept>
#include <string>

namespace sabo {

class InputError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

}  // namespace sabo
