// The Simulation driven one step at a time from Python: the caller gives each target (a moment or
// a twist), the library solves the step with the GIL released, and the state comes back as numpy
// arrays (copies: the next step replaces the library's own).
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include "bindings.hpp"
#include "torslip/run/simulation.hpp"

namespace py = pybind11;

namespace torslip::python {

namespace {

py::array_t<double> copy(const Eigen::VectorXd& v) {
  py::array_t<double> a(v.size());
  std::copy(v.data(), v.data() + v.size(), a.mutable_data());
  return a;
}

py::array_t<int> copy(const Eigen::VectorXi& v) {
  py::array_t<int> a(v.size());
  std::copy(v.data(), v.data() + v.size(), a.mutable_data());
  return a;
}

// 2N interleaved (x, y) values as an N × 2 array.
py::array_t<double> pairs(const Eigen::VectorXd& v) {
  py::array_t<double> a({static_cast<py::ssize_t>(v.size() / 2), py::ssize_t{2}});
  std::copy(v.data(), v.data() + v.size(), a.mutable_data());
  return a;
}

py::dict motion(const RigidMotion& m) {
  py::dict d;
  d["dx"] = m.dx;
  d["dy"] = m.dy;
  d["twist"] = m.twist;
  return d;
}

// The grid's arrays, by the names of the run file's /grid group.
py::dict grid_arrays(const Simulation& sim) {
  const ContactGrid& g = sim.grid();
  py::dict d;
  d["x"] = copy(g.x);
  d["y"] = copy(g.y);
  d["area"] = copy(g.area);
  d["P"] = copy(g.P);
  d["pressure"] = copy(g.pressure);
  d["friction"] = copy(g.friction);
  d["region"] = copy(g.region);
  if (g.r_inner.size() > 0) {
    d["r_inner"] = copy(g.r_inner);
    d["r_outer"] = copy(g.r_outer);
  } else {
    d["ix"] = copy(g.ix);
    d["iy"] = copy(g.iy);
  }
  d["h"] = g.h;
  d["x0"] = g.x0;
  d["y0"] = g.y0;
  return d;
}

// One step to `value`: the step's numbers, its status and, when it did not finish, why.
py::dict step(Simulation& sim, double value, int segment) {
  DrivenStep s;
  {
    py::gil_scoped_release release;
    s = sim.step(Target{value, segment});
  }
  py::dict d;
  d["status"] = status_name(s.status);
  d["message"] = s.message;
  d["target"] = value;
  if (s.status != RunStatus::done) return d;
  const StepData& data = s.data;
  d["step"] = data.index;
  d["segment"] = segment;
  d["M"] = data.state->M;
  d["motion"] = motion(data.state->motion);
  d["increment"] = motion(data.increment);
  d["iterations"] = data.iterations;
  d["linear_iterations"] = data.linear_iterations;
  d["substeps"] = data.substeps;
  d["residual"] = data.residual;
  d["dissipation"] = data.dissipation;
  d["wall_time"] = data.wall_time;
  return d;
}

}  // namespace

void bind_simulation(py::module_& m) {
  py::class_<Simulation>(m, "Simulation")
      .def(py::init<const SceneConfig&>(), py::arg("scene"), py::call_guard<py::gil_scoped_release>())
      .def("step", &step, py::arg("value"), py::arg("segment") = 0)
      .def("reset", &Simulation::reset)
      .def_property_readonly("forces", [](const Simulation& s) { return pairs(s.state().F); })
      .def_property_readonly("slip_increment", [](const Simulation& s) { return pairs(s.state().s); })
      .def_property_readonly("slip", [](const Simulation& s) { return copy(s.state().slip); })
      .def_property_readonly("motion", [](const Simulation& s) { return motion(s.state().motion); })
      .def_property_readonly("M", [](const Simulation& s) { return s.state().M; })
      .def_property_readonly("grid", &grid_arrays)
      .def_property_readonly("rings", [](const Simulation& s) { return s.method() == Method::axisym; })
      .def_property_readonly("max_moment", &Simulation::max_moment)
      .def_property_readonly("warnings", &Simulation::warnings)
      .def_property_readonly("solver", [](const Simulation& s) { return s.solver().name(); })
      .def_property_readonly("operator", &Simulation::operator_name)
      .def_property_readonly("setup_time", &Simulation::setup_time);
}

}  // namespace torslip::python
