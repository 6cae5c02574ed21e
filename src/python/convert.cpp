#include "convert.hpp"

#include <pybind11/numpy.h>

#include <charconv>
#include <cmath>
#include <limits>
#include <memory>
#include <stdexcept>
#include <vector>

#include "rmpcatch/config/config.hpp"

namespace rmpcatch::python {

std::string scenarioArg(const std::optional<std::string>& path) {
  requireNonEmptyPath(path, "scenario", "None flies the embedded default");
  return path.value_or("");
}

void requireNonEmptyPath(const std::optional<std::string>& path, const char* name, const char* none_means) {
  if (path && path->empty()) {
    throw config::ConfigError(std::string(name) + ": an empty path ('') is not a file or folder (" + none_means + ")");
  }
}

std::uint64_t seedArg(const py::handle& value, const std::string& where, const std::string& key) {
  auto type_error = [&] {
    throw py::type_error(where + ": " + key + ": must be an integer in [0, 18446744073709551615], got " +
                         std::string(py::repr(value)) + " (" + Py_TYPE(value.ptr())->tp_name + ")");
  };
  // bool is an int to Python (and numpy's bool_ has __index__), but True is no seed.
  if (PyBool_Check(value.ptr())) type_error();
  if (py::hasattr(value, "dtype") && py::str(value.attr("dtype").attr("kind")).cast<std::string>() == "b") type_error();
  PyObject* index = PyNumber_Index(value.ptr());  // int, numpy integers; not float or str
  if (!index) {
    PyErr_Clear();
    type_error();
  }
  const std::string text = py::str(py::reinterpret_steal<py::object>(index));
  YAML::Node doc(YAML::NodeType::Map);
  doc[key] = text;
  auto origins = std::make_shared<config::Origins>();
  (*origins)[""] = where;
  return config::ConfigNode(doc, "", origins).getUint64(key);
}

std::string pythonAdvice(const std::string& message) {
  static const std::pair<const char*, const char*> kAdvice[] = {
      // FlightFolder (run --out)
      {"choose another --out or pass --force",
       "choose another out folder (from Python a flight is never replaced: remove the folder to fly there again)"},
      {"choose another --out, or pass --force to replace it",
       "choose another out folder (from Python nothing is replaced: remove the folder to fly there)"},
      // runCampaign
      {"pass --resume to continue it or choose another --out", "pass resume=True to continue it or choose another out"},
      {"(the campaign file, --set or the defaults changed)", "(the campaign file, overrides or the defaults changed)"},
  };
  std::string m = message;
  for (const auto& [cli, python] : kAdvice) {
    const auto at = m.find(cli);
    if (at != std::string::npos) m.replace(at, std::char_traits<char>::length(cli), python);
  }
  return m;
}

py::object toPython(const nlohmann::json& j) {
  using T = nlohmann::json::value_t;
  switch (j.type()) {
    case T::boolean: return py::bool_(j.get<bool>());
    case T::number_integer: return py::int_(j.get<std::int64_t>());
    case T::number_unsigned: return py::int_(j.get<std::uint64_t>());
    case T::number_float: {
      const double x = j.get<double>();
      return std::isfinite(x) ? py::object(py::float_(x)) : py::none();
    }
    case T::string: return py::str(j.get_ref<const std::string&>());
    case T::array: {
      py::list l;
      for (const auto& e : j) l.append(toPython(e));
      return l;
    }
    case T::object: {
      py::dict d;
      for (const auto& [k, v] : j.items()) d[py::str(k)] = toPython(v);
      return d;
    }
    default: return py::none();
  }
}

py::dict logColumns(const std::string& csv) {
  std::vector<std::string> names;
  std::vector<std::vector<double>> columns;
  std::size_t pos = 0;
  const std::size_t header_end = csv.find('\n');
  if (header_end == std::string::npos) return py::dict();
  for (std::size_t a = 0; a <= header_end;) {
    std::size_t b = csv.find(',', a);
    if (b == std::string::npos || b > header_end) b = header_end;
    names.emplace_back(csv.substr(a, b - a));
    a = b + 1;
  }
  columns.resize(names.size());
  pos = header_end + 1;
  while (pos < csv.size()) {
    const std::size_t end = csv.find('\n', pos) == std::string::npos ? csv.size() : csv.find('\n', pos);
    std::size_t col = 0;
    for (std::size_t a = pos; a <= end && col < names.size(); ++col) {
      std::size_t b = csv.find(',', a);
      if (b == std::string::npos || b > end) b = end;
      double x = std::numeric_limits<double>::quiet_NaN();
      if (csv.compare(a, b - a, "nan") != 0) {
        const auto r = std::from_chars(csv.data() + a, csv.data() + b, x);
        if (r.ec != std::errc() || r.ptr != csv.data() + b) {
          throw std::runtime_error("log.csv: cannot read '" + csv.substr(a, b - a) + "' in column " + names[col]);
        }
      }
      columns[col].push_back(x);
      a = b + 1;
    }
    if (col != names.size()) throw std::runtime_error("log.csv: a row has " + std::to_string(col) + " of " +
                                                      std::to_string(names.size()) + " columns");
    pos = end + 1;
  }
  py::dict out;
  for (std::size_t c = 0; c < names.size(); ++c) {
    out[py::str(names[c])] = py::array_t<double>(static_cast<py::ssize_t>(columns[c].size()), columns[c].data());
  }
  return out;
}

namespace {

template <class T>
bool parseAll(const std::vector<std::vector<std::string>>& rows, std::size_t c, std::vector<T>& out) {
  out.clear();
  for (const auto& row : rows) {
    const std::string& f = row[c];
    T x{};
    const auto r = std::from_chars(f.data(), f.data() + f.size(), x);
    if (f.empty() || r.ec != std::errc() || r.ptr != f.data() + f.size()) return false;
    out.push_back(x);
  }
  return true;
}

template <class T>
py::array_t<T> toArray(const std::vector<T>& v) {
  return py::array_t<T>(static_cast<py::ssize_t>(v.size()), v.data());
}

}  // namespace

py::dict tableColumns(const campaign::CsvTable& t) {
  py::dict out;
  std::vector<std::int64_t> ints;
  std::vector<std::uint64_t> uints;
  std::vector<double> doubles;
  for (std::size_t c = 0; c < t.header.size(); ++c) {
    const py::str name(t.header[c]);
    // Integers only where the campaign writes counts (resultsRow, seriesLines):
    // a metric such as time_in_mode_s.catch stays float64 even when every value is "0".
    const bool seed = t.header[c] == "seed";
    const bool integer = t.header[c] == "index" || seed || t.header[c] == "success" ||
                         t.header[c] == "physics_steps" || t.header[c] == "mode";
    // Seeds are uint64 whatever their size (never float64, which would round
    // them above 2^53); a seed field that is not one keeps the column as text.
    if (seed && !t.rows.empty()) {
      if (parseAll(t.rows, c, uints)) {
        out[name] = toArray(uints);
      } else {
        py::list l;
        for (const auto& row : t.rows) l.append(py::str(row[c]));
        out[name] = py::module_::import("numpy").attr("array")(l, py::arg("dtype") = "str");
      }
      continue;
    }
    if (integer && !t.rows.empty() && parseAll(t.rows, c, ints)) {
      out[name] = toArray(ints);
      continue;
    }
    if (integer && !t.rows.empty() && parseAll(t.rows, c, uints)) {
      out[name] = toArray(uints);
      continue;
    }
    bool bools = !t.rows.empty(), numbers = true, any_number = false;
    doubles.clear();
    for (const auto& row : t.rows) {
      const std::string& f = row[c];
      bools = bools && (f == "true" || f == "false");
      double x = std::numeric_limits<double>::quiet_NaN();
      if (!f.empty() && f != "nan") {
        const auto r = std::from_chars(f.data(), f.data() + f.size(), x);
        if (r.ec != std::errc() || r.ptr != f.data() + f.size()) numbers = false;
      }
      any_number = any_number || !f.empty();
      doubles.push_back(x);
    }
    if (bools) {
      py::array_t<bool> a(static_cast<py::ssize_t>(t.rows.size()));
      for (std::size_t i = 0; i < t.rows.size(); ++i) a.mutable_data()[i] = t.rows[i][c] == "true";
      out[name] = a;
    } else if (numbers && any_number) {
      out[name] = toArray(doubles);
    } else {
      py::list l;
      for (const auto& row : t.rows) l.append(py::str(row[c]));
      out[name] = py::module_::import("numpy").attr("array")(l, py::arg("dtype") = "str");
    }
  }
  return out;
}

}  // namespace rmpcatch::python
