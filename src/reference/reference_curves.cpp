// The closed form along a run, for the /reference group (torslip/reference/reference_curves.hpp).
#include "torslip/reference/reference_curves.hpp"

#include <algorithm>
#include <cmath>

namespace torslip {
namespace {

constexpr int curve_points_per_step = 8;
constexpr std::size_t curve_points_max = 8000;
constexpr int traction_radii = 600;  // r from 0 to a
constexpr int cycle_points = 200;    // per half of the dissipation curve

// n points from lo to hi, the last exactly hi (numpy.linspace).
std::vector<double> linspace(double lo, double hi, int n) {
  std::vector<double> v(n);
  const double step = (hi - lo) / (n - 1);
  for (int i = 0; i < n; ++i) v[i] = i * step + lo;
  v[n - 1] = hi;
  return v;
}

// The history from the unloaded state with each step cut in equal pieces.
std::vector<double> refined(const std::vector<double>& values) {
  const int pieces = static_cast<int>(std::clamp<std::size_t>(
      curve_points_max / std::max<std::size_t>(values.size(), 1), 1, curve_points_per_step));
  std::vector<double> out = {0.0};
  double last = 0.0;
  for (double x : values) {
    for (int k = 1; k <= pieces; ++k)
      out.push_back(k == pieces ? x : last + (x - last) * (double(k) / pieces));
    last = x;
  }
  return out;
}

// Stick radii over a: geometric towards c = a (small amplitudes, log axes), then even to 0.
std::vector<double> cycle_stick_radii(double a) {
  std::vector<double> c;
  const double l0 = std::log10(1e-6), l1 = std::log10(0.5);
  const std::vector<double> e = linspace(l0, l1, cycle_points);
  for (int i = 0; i < cycle_points; ++i)
    c.push_back(a * (1.0 - (i == 0 ? 1e-6 : i == cycle_points - 1 ? 0.5 : std::pow(10.0, e[i]))));
  const std::vector<double> even = linspace(0.5, 0.0, cycle_points);
  for (int i = 1; i < cycle_points; ++i) c.push_back(a * even[i]);
  return c;
}

bool usable(const SceneReference& r) {
  for (double v : {r.a, r.P, r.f, r.p0, r.E_star, r.G_pair, r.max_moment, r.f * r.p0 / r.G_pair})
    if (!std::isfinite(v) || !(v > 0.0)) return false;
  return true;
}

}  // namespace

std::optional<SceneReference> usable_reference(const SceneConfig& scene) {
  std::optional<SceneReference> ref = contact_reference(scene);
  if (!ref || !usable(*ref)) return std::nullopt;
  return ref;
}

ReferenceCurves reference_curves(const SceneReference& ref, Control control,
                                 const std::vector<double>& values, bool traction) {
  ReferenceCurves out;
  out.steps = reference_path(ref, control, values);
  out.curve = reference_path(ref, control, refined(values));
  // Each costs tens of milliseconds: only where the run has cycles or a traction field to set it beside.
  if (out.steps.reversed) {
    out.cycle_stick_radius = cycle_stick_radii(ref.a);
    for (double c : out.cycle_stick_radius) {
      out.cycle_amplitude.push_back(ref.moment_at_stick_radius(c));
      out.cycle_dissipation.push_back(ref.cycle_dissipation(c));
    }
  }
  if (traction && !values.empty()) {
    out.traction_r = linspace(0.0, ref.a, traction_radii);
    for (double r : out.traction_r) out.friction_bound.push_back(ref.f * ref.pressure(r));
    out.traction_tau = reference_traction(ref, control, values, out.traction_r);
  }
  return out;
}

}  // namespace torslip
