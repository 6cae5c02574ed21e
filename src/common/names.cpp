#include "rmpcatch/common/names.hpp"

#include <algorithm>
#include <stdexcept>

namespace rmpcatch {

std::size_t nameIndex(const std::vector<std::string>& names, const std::string& name, const char* what) {
  const auto it = std::find(names.begin(), names.end(), name);
  if (it == names.end()) throw std::invalid_argument(std::string(what) + ": unknown '" + name + "'");
  return static_cast<std::size_t>(it - names.begin());
}

}  // namespace rmpcatch
