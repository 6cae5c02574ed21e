#pragma once
// The one-line message of the ConfigError that `f` throws ("" when it throws none).
#include <functional>
#include <string>

#include "rmpcatch/config/config.hpp"

namespace test_util {

inline std::string configErrorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const rmpcatch::config::ConfigError& e) {
    return e.what();
  }
  return "";
}

}  // namespace test_util
