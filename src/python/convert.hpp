#pragma once
// C++ results → Python values: summary.json's document as a dict, log.csv's
// text as columns of numpy arrays.
#include <pybind11/pybind11.h>

#include <nlohmann/json.hpp>
#include <string>

namespace rmpcatch::python {

namespace py = pybind11;

/// The JSON document as Python dict/list/str/int/float/bool/None, with
/// non-finite numbers as None (summary.json writes them as null).
py::object toPython(const nlohmann::json& j);

/// log.csv's text as {column name: 1-D float64 array}, in the file's column order.
py::dict logColumns(const std::string& csv);

}  // namespace rmpcatch::python
