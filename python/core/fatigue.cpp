// The fatigue criteria of src/stress for stress histories given from Python: numpy arrays of shape
// (histories, steps, 6), the components in the order xx, yy, zz, yz, xz, xy (python/torslip/_fatigue.py
// reshapes the user's (..., steps, 6)).
#include <pybind11/eigen.h>
#include <pybind11/numpy.h>

#include <stdexcept>

#include "bindings.hpp"
#include "torslip/stress/fatigue.hpp"

namespace py = pybind11;

namespace torslip::python {

namespace {

using HistoryArray = py::array_t<double, py::array::c_style | py::array::forcecast>;
using RowHistory = Eigen::Map<const Eigen::Matrix<double, Eigen::Dynamic, 6, Eigen::RowMajor>>;

// One index per history; the GIL is released while the criteria run.
py::array_t<double> indices(const HistoryArray& sigma, const std::string& name, double sigma_w,
                            double tau_w) {
  if (sigma.ndim() != 3 || sigma.shape(2) != 6 || sigma.shape(1) < 1)
    throw std::invalid_argument("fatigue_index: sigma must have the shape (histories, steps >= 1, 6)");
  const FatigueCriterion criterion = parse_fatigue_criterion(name);
  const FatigueLimits limits{sigma_w, tau_w};
  check_fatigue_limits(criterion, limits);
  const py::ssize_t count = sigma.shape(0), steps = sigma.shape(1);
  py::array_t<double> out(count);
  double* result = out.mutable_data();
  const double* data = sigma.data();
  {
    py::gil_scoped_release release;
    for (py::ssize_t i = 0; i < count; ++i) {
      const StressHistory history = RowHistory(data + i * steps * 6, steps, 6);
      result[i] = fatigue_index(history, criterion, limits);
    }
  }
  return out;
}

py::array_t<double> ruiz(const Eigen::VectorXd& tangential_stress, const Eigen::VectorXd& traction,
                         const Eigen::VectorXd& slip_amplitude, double reference) {
  const Eigen::VectorXd k = ruiz_parameter(tangential_stress, traction, slip_amplitude, reference);
  return py::array_t<double>(k.size(), k.data());
}

// The critical plane of one history (steps, 6) by Findley or SWT: the index, the normal, the
// stresses on the plane and the number of planes the search evaluated.
py::dict plane(const HistoryArray& sigma, const std::string& name, double sigma_w, double tau_w,
               double coarse_step_degrees, bool refine) {
  if (sigma.ndim() != 2 || sigma.shape(1) != 6 || sigma.shape(0) < 1)
    throw std::invalid_argument("critical_plane: sigma must have the shape (steps >= 1, 6)");
  const FatigueCriterion criterion = parse_fatigue_criterion(name);
  if (criterion != FatigueCriterion::findley && criterion != FatigueCriterion::swt)
    throw std::invalid_argument("critical_plane: the criterion must be findley or swt, not " + name);
  if (!(coarse_step_degrees > 0.0 && coarse_step_degrees <= 90.0))
    throw std::invalid_argument("critical_plane: coarse_step must be in (0, 90] degrees");
  const StressHistory history = RowHistory(sigma.data(), sigma.shape(0), 6);
  PlaneSearch search;
  search.coarse_step = coarse_step_degrees * 3.14159265358979323846 / 180.0;
  search.refine = refine;
  const FatigueLimits limits{sigma_w, tau_w};
  const CriticalPlane p = criterion == FatigueCriterion::findley
                              ? findley(history, limits, search)
                              : smith_watson_topper(history, limits, search);
  py::dict out;
  out["index"] = p.value;
  out["normal"] = py::array_t<double>(3, p.normal.data());
  out["shear_amplitude"] = p.shear_amplitude;
  out["normal_max"] = p.normal_max;
  out["normal_amplitude"] = p.normal_amplitude;
  out["planes"] = p.planes;
  return out;
}

}  // namespace

void bind_fatigue(py::module_& m) {
  m.def("fatigue_index", &indices, py::arg("sigma"), py::arg("criterion"), py::arg("sigma_w"),
        py::arg("tau_w"), "One fatigue index per stress history of sigma (histories, steps, 6)");
  m.def("ruiz_parameter", &ruiz, py::arg("tangential_stress"), py::arg("traction"), py::arg("slip_amplitude"),
        py::arg("reference"), "Ruiz's fretting damage parameter per surface point");
  m.def("critical_plane", &plane, py::arg("sigma"), py::arg("criterion"), py::arg("sigma_w"),
        py::arg("tau_w"), py::arg("coarse_step"), py::arg("refine"),
        "The critical plane of one stress history (steps, 6)");
}

}  // namespace torslip::python
