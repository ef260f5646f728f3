// The scene: read and checked by the library's own reader, from a file or from YAML text (a dict
// reaches it as YAML text, dumped in Python), so that every message is the program's.
#include <pybind11/stl.h>

#include <vector>

#include "bindings.hpp"
#include "torslip/input/scene.hpp"
#include "torslip/input/solver_choice.hpp"

namespace py = pybind11;

namespace torslip::python {

namespace {

std::vector<std::string> fields_of(const SceneConfig& s) {
  std::vector<std::string> fields;
  if (s.output.traction) fields.emplace_back("traction");
  if (s.output.state) fields.emplace_back("state");
  return fields;
}

}  // namespace

void bind_scene(py::module_& m) {
  py::class_<SceneConfig>(m, "Scene", "a scene read and checked by torslip's reader")
      .def_readonly("path", &SceneConfig::path, "the file (or the name given for a text)")
      .def_readonly("text", &SceneConfig::text, "the scene's YAML text")
      .def_readonly("title", &SceneConfig::title)
      .def_property_readonly(
          "control",
          [](const SceneConfig& s) { return s.history.control == Control::moment ? "moment" : "twist"; })
      .def_property_readonly(
          "method", [](const SceneConfig& s) { return method_words[static_cast<int>(resolved_method(s))]; })
      .def_property_readonly("output_file", [](const SceneConfig& s) { return s.output.file; })
      .def_property_readonly("output_csv", [](const SceneConfig& s) { return s.output.csv; })
      .def_property_readonly("fields", &fields_of)
      .def("__repr__", [](const SceneConfig& s) {
        return "<torslip.Scene " + (s.title.empty() ? s.path : s.title) + ">";
      });
  m.def("load_scene", &load_scene, py::arg("path"), py::call_guard<py::gil_scoped_release>());
  m.def("parse_scene", &parse_scene, py::arg("text"), py::arg("name"), py::arg("base_dir") = ".",
        py::call_guard<py::gil_scoped_release>());
}

}  // namespace torslip::python
