#pragma once
// C++ results → Python values: summary.json's document as a dict, log.csv's
// text and a campaign's CSV tables as columns of numpy arrays.
#include <pybind11/pybind11.h>

#include <nlohmann/json.hpp>
#include <optional>
#include <stdexcept>
#include <string>
#include <typeinfo>

#include "rmpcatch/campaign/campaign_results.hpp"
#include "rmpcatch/runner/output.hpp"

namespace rmpcatch::python {

namespace py = pybind11;

/// A scenario path from Python for config::loadScenario: None → "" (the
/// embedded default); an empty path is a ConfigError, never the default (the
/// CLI refuses it too). The file itself is checked by readConfigFile.
std::string scenarioArg(const std::optional<std::string>& path);

/// A folder or file argument `name` from Python that, when given, must not be
/// empty (None is how to say "none"): ConfigError "NAME: an empty path (...)".
void requireNonEmptyPath(const std::optional<std::string>& path, const char* name, const char* none_means);

/// A seed from Python, by the rule YAML's scenario.seed is read with
/// (ConfigNode::getUint64, one parser): an int-like object (int, numpy
/// integer; not bool, float or str) is written as its decimal text and parsed
/// there, so it is exactly that unsigned 64-bit value or a ConfigError
/// (ValueError) "WHERE: KEY: must be an integer in [0, 18446744073709551615],
/// got '-1'"; another type is a TypeError with the same rule.
std::uint64_t seedArg(const py::handle& value, const std::string& where, const std::string& key = "seed");

/// An error text of the experiments layer with the CLI's advice ("pass
/// --force", "pass --resume", "choose another --out", "--set") said as a
/// Python caller follows it (out=, resume=True, overrides); other text unchanged.
std::string pythonAdvice(const std::string& message);

/// Runs `work` with the GIL released; a plain std::runtime_error it throws
/// (not a subclass: ConfigError's text is the CLI's on purpose, "--set: ...")
/// comes back with pythonAdvice() applied.
template <class Work>
void withoutGilPythonAdvice(const Work& work);

/// The JSON document as Python dict/list/str/int/float/bool/None, with
/// non-finite numbers as None (summary.json writes them as null).
py::object toPython(const nlohmann::json& j);

/// log.csv's text as {column name: 1-D float64 array}, in the file's column order.
py::dict logColumns(const std::string& csv);

/// A campaign CSV table (results.csv, series.csv; campaign::readCsv) as
/// {column: 1-D array}: seed uint64 (str if a field is not a uint64: never
/// float64), the count columns (index, success, physics_steps, mode) int64
/// (uint64 when a value needs it) when every field is an integer; bool where every field is true/false; float64 where every
/// field is a number, "nan" or empty (empty → NaN) and one is not empty; str otherwise.
py::dict tableColumns(const campaign::CsvTable& table);

template <class Work>
void withoutGilPythonAdvice(const Work& work) {
  std::string advised;
  try {
    py::gil_scoped_release nogil;
    work();
    return;
  } catch (const std::runtime_error& e) {
    // ConfigError etc.: the CLI's text, kept; a flight folder's refusal gets the Python advice.
    if (typeid(e) != typeid(std::runtime_error) && typeid(e) != typeid(runner::FolderTaken)) throw;
    advised = pythonAdvice(e.what());
    if (advised == e.what()) throw;
  }
  throw std::runtime_error(advised);
}

}  // namespace rmpcatch::python
