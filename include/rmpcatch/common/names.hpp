#pragma once
// Choices named in the configuration, parsed once at the edge into an enum
// whose values are the indices of their names (e.g. sim::PathKind).
#include <cstddef>
#include <string>
#include <vector>

namespace rmpcatch {

/// The index of `name` in `names`; std::invalid_argument "WHAT: unknown 'NAME'" when it is not there.
std::size_t nameIndex(const std::vector<std::string>& names, const std::string& name, const char* what);

}  // namespace rmpcatch
