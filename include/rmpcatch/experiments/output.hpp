#pragma once
// Writing results: files appear complete or not at all (temp file + rename),
// and a results folder that already holds a flight is never overwritten
// unless asked.
#include <nlohmann/json.hpp>
#include <yaml-cpp/yaml.h>

#include <string>

namespace rmpcatch::experiments {

/// Writes `content` to `path` atomically: a temporary file in the same folder,
/// flushed, then renamed over `path`. Throws std::runtime_error on failure.
void writeFileAtomic(const std::string& path, const std::string& content);

/// Reads the whole file at `path` into `out`; false when it cannot be opened or read.
bool readWholeFile(const std::string& path, std::string& out);

/// Creates `dir` (and parents). With overwrite = false, throws
/// std::runtime_error when it already holds a summary.json.
void prepareOutputDir(const std::string& dir, bool overwrite);

/// YAML → JSON with typed scalars (numbers, booleans, null, strings).
nlohmann::json yamlToJson(const YAML::Node& node);

/// Formats a double for CSV/JSON with round-trip precision ("nan" for NaN).
std::string fmtDouble(double x);

}  // namespace rmpcatch::experiments
