#include "python/json_objects.hpp"

#include <nlohmann/json.hpp>

namespace py = pybind11;

namespace smarm::python {

py::object to_python(const nlohmann::json& j) {
  // NaN has no JSON spelling: the core writes it as null, and so does this.
  return py::module_::import("json").attr("loads")(
      j.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace));
}

nlohmann::json from_python(py::handle value) {
  const std::string text = py::module_::import("json")
                               .attr("dumps")(value, py::arg("allow_nan") = false)
                               .cast<std::string>();
  return nlohmann::json::parse(text);
}

std::string override_text(py::handle value) {
  if (py::isinstance<py::bool_>(value)) return value.cast<bool>() ? "true" : "false";
  if (py::isinstance<py::int_>(value) || py::isinstance<py::float_>(value)) {
    return py::repr(value).cast<std::string>();
  }
  if (py::isinstance<py::str>(value)) return value.cast<std::string>();
  return from_python(value).dump();
}

}  // namespace smarm::python
