#pragma once
// Files compiled into the binary (models/*.xml, config/*.yaml), looked up by
// their path relative to the source tree, e.g. "models/hexacopter.xml".
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace rmpcatch {

namespace detail {
struct ResourceEntry {
  const char* name;
  std::string_view data;
};
extern const ResourceEntry kResources[];
extern const std::size_t kResourceCount;
}  // namespace detail

/// The embedded file `name`, or nullopt when there is none.
std::optional<std::string_view> resource(std::string_view name);

/// Names of all embedded files starting with `prefix`.
std::vector<std::string> resourceNames(std::string_view prefix = {});

}  // namespace rmpcatch
