// Compiled into the resources library (not the common layer): it needs the
// generated table. Named .cc so the common layer's *.cpp glob skips it.
#include "rmpcatch/common/resources.hpp"

namespace rmpcatch {

std::optional<std::string_view> resource(std::string_view name) {
  for (std::size_t i = 0; i < detail::kResourceCount; ++i) {
    if (name == detail::kResources[i].name) return detail::kResources[i].data;
  }
  return std::nullopt;
}

std::vector<std::string> resourceNames(std::string_view prefix) {
  std::vector<std::string> out;
  for (std::size_t i = 0; i < detail::kResourceCount; ++i) {
    std::string_view n = detail::kResources[i].name;
    if (n.substr(0, prefix.size()) == prefix) out.emplace_back(n);
  }
  return out;
}

}  // namespace rmpcatch
