#include "convert.hpp"

#include <pybind11/numpy.h>

#include <charconv>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <vector>

namespace rmpcatch::python {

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

}  // namespace rmpcatch::python
