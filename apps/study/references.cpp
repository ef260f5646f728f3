// Richardson extrapolation of a study's finest grids, and the closed form under twist control.
#include "references.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <iomanip>
#include <limits>
#include <sstream>

#include "common.hpp"
#include "torslip/geometry/hertz.hpp"
#include "torslip/history/history.hpp"
#include "torslip/reference/closed_forms.hpp"

namespace torslip {

std::optional<RichardsonLimit> richardson_limit(const std::array<double, 3>& h,
                                                const std::array<double, 3>& v) {
  const double d01 = v[0] - v[1], d12 = v[1] - v[2];
  if (!(d01 * d12 > 0.0)) return std::nullopt;
  // Solve (h0^p − h1^p)/(h1^p − h2^p) = d01/d12 for p by bisection: with v = L + C h^p the
  // differences are C (h0^p − h1^p) and C (h1^p − h2^p), whatever the ratios of the grids.
  auto ratio = [&](double p) {
    return (std::pow(h[0], p) - std::pow(h[1], p)) / (std::pow(h[1], p) - std::pow(h[2], p));
  };
  double lo = 0.1, hi = 8.0;
  const double target = d01 / d12;
  if (!((ratio(lo) - target) * (ratio(hi) - target) < 0.0)) return std::nullopt;
  for (int it = 0; it < 200; ++it) {
    const double mid = 0.5 * (lo + hi);
    ((ratio(lo) - target) * (ratio(mid) - target) <= 0.0 ? hi : lo) = mid;
  }
  const double p = 0.5 * (lo + hi);
  return RichardsonLimit{v[2] + (v[2] - v[1]) / (std::pow(h[1] / h[2], p) - 1.0), p};
}

namespace study {

namespace {

// The virgin moment M_v(β) of the closed form: the stick radius c whose virgin twist is |β| (the
// twist falls from +inf at c = 0 to 0 at c = a), by bisection, then the moment that gives c.
std::function<double(double)> virgin_moment(const SceneConfig& scene, const SceneReference& ref) {
  const bool hertz = scene.contact.hertz || scene.contact.profile ||
                     scene.contact.regions[0].pressure.kind == PressureConfig::Kind::hertz;
  const double a = ref.a, f = ref.f, P = ref.P, G = ref.G_pair;
  return [=](double beta) {
    double lo = 0.0, hi = a;
    for (int it = 0; it < 200; ++it) {
      const double mid = 0.5 * (lo + hi);
      if (mid == lo || mid == hi) break;
      const double twist = hertz ? reference::lubkin_twist_at_stick_radius(mid, f, P, a, G)
                                 : reference::uniform_twist_at_stick_radius(mid, f, P, a, G);
      (twist > std::abs(beta) ? lo : hi) = mid;
    }
    const double c = 0.5 * (lo + hi);
    const double M = hertz ? reference::lubkin_moment(c, f, P, a) : reference::uniform_moment(c, f, P, a);
    return std::copysign(M, beta);
  };
}

// Cattaneo and Mindlin's virgin curve of the scene's Hertz contact: Q -> dx (force control) or its
// inverse dx -> Q (displacement control, by bisection on Q in (−fP, fP)).
std::function<double(double)> cattaneo_virgin(const SceneConfig& scene, bool force_control) {
  const HertzConfig& hz = *scene.contact.hertz;
  const double a = hertz_spheres(scene.body1, scene.body2, hz.R1, hz.R2, hz.P).a;
  const double G2 = scene.body2.rigid ? std::numeric_limits<double>::infinity() : scene.body2.shear_modulus();
  const double S = reference::tangential_compliance(scene.body1.shear_modulus(), scene.body1.nu, G2,
                                                    scene.body2.rigid ? 0.0 : scene.body2.nu);
  const double f = *scene.friction, P = hz.P;
  const auto delta = [=](double Q) { return reference::cattaneo_displacement(Q, f, P, a, S); };
  if (force_control) return delta;
  return [=](double dx) {
    double lo = 0.0, hi = f * P;
    for (int it = 0; it < 200 && lo < hi; ++it) {
      const double mid = 0.5 * (lo + hi);
      if (mid == lo || mid == hi) break;
      (delta(mid) < std::abs(dx) ? lo : hi) = mid;
    }
    return std::copysign(0.5 * (lo + hi), dx);
  };
}

}  // namespace

std::optional<SeriesReference> tangential_closed_form(const SceneConfig& scene) {
  const HistoryConfig& h = scene.history;
  if (!scene.contact.hertz || !scene.friction || !h.tangential || h.varying_load ||
      h.control != Control::moment || h.y != Drive::force)
    return std::nullopt;
  std::array<double, n_sides> start{};
  start[side_normal] = scene.contact.hertz->P;
  std::vector<double> x;
  for (const Target& t : expand_history(h, start)) {
    if (t.value != 0.0 || t.side[side_y] != 0.0) return std::nullopt;
    x.push_back(t.side[side_x]);
  }
  const bool force_control = h.x == Drive::force;
  const std::function<double(double)> virgin = cattaneo_virgin(scene, force_control);
  SeriesReference out;
  out.kind = "closed form";
  reference::MasingMemory memory(virgin);
  for (double v : x) out.series.push_back(memory.twist(v));  // the Masing rule of any virgin curve
  if (const auto cycle = last_cycle(x)) {
    // The loop's area is the same whichever of force and displacement drives it.
    const std::function<double(double)> delta = cattaneo_virgin(scene, true);
    const double Q_star = force_control ? std::get<2>(*cycle) : virgin(std::get<2>(*cycle));
    out.dissipation = reference::cycle_dissipation(delta, Q_star);
  }
  return out;
}

std::optional<SceneReference> twist_control_reference(const SceneConfig& scene) {
  // Torsion alone, at a constant load: other channels change the answer.
  if (scene.history.control != Control::twist || scene.history.tangential || scene.history.varying_load)
    return std::nullopt;
  SceneConfig moment_control = scene;
  moment_control.history.control = Control::moment;
  return scene_reference(moment_control);
}

SeriesReference closed_form_moments(const SceneConfig& scene, const SceneReference& ref,
                                    const std::vector<double>& twists) {
  SeriesReference out;
  out.kind = "closed form";
  const std::function<double(double)> Mv = virgin_moment(scene, ref);
  reference::MasingMemory memory(Mv);
  for (double beta : twists)
    out.series.push_back(memory.twist(beta));  // the roles swap: twist in, moment out
  if (const auto cycle = last_cycle(twists))
    out.dissipation = reference::cycle_dissipation(ref.virgin_twist, Mv(std::get<2>(*cycle)));
  return out;
}

SeriesReference richardson_reference(std::vector<GridSeries> rows) {
  SeriesReference out;
  std::sort(rows.begin(), rows.end(), [](const GridSeries& x, const GridSeries& y) { return x.h > y.h; });
  if (rows.size() < 3) {
    out.why_none = "fewer than three grids finished";
    return out;
  }
  const GridSeries &r0 = rows[rows.size() - 3], &r1 = rows[rows.size() - 2], &r2 = rows.back();
  out.grids = {r0.grid_n, r1.grid_n, r2.grid_n};
  const std::array<double, 3> h = {r0.h, r1.h, r2.h};
  const std::vector<double>&s0 = *r0.series, &s1 = *r1.series, &s2 = *r2.series;
  if (r0.dissipation && r1.dissipation && r2.dissipation)
    if (const auto w = richardson_limit(h, {*r0.dissipation, *r1.dissipation, *r2.dissipation})) {
      out.dissipation = w->value;
      out.dissipation_order = w->order;
    }
  const auto limit = richardson_limit(h, {s0.back(), s1.back(), s2.back()});
  if (!limit) {
    std::ostringstream m;
    m << std::setprecision(6) << "the final values of the three finest grids (n = " << r0.grid_n << ", "
      << r1.grid_n << ", " << r2.grid_n << ": " << s0.back() << ", " << s1.back() << ", " << s2.back()
      << ") do not converge monotonically with an order between 0.1 and 8";
    out.why_none = m.str();
    return out;
  }
  out.kind = "richardson";
  out.order = limit->order;
  // Each step extrapolated with the final value's order: a step's own three values need not
  // converge monotonically (the stick boundary moves by whole elements), and one order for the
  // series gives every step a limit.
  if (s1.size() == s2.size()) {
    const double r = std::pow(h[1] / h[2], limit->order) - 1.0;
    for (std::size_t i = 0; i < s2.size(); ++i) out.series.push_back(s2[i] + (s2[i] - s1[i]) / r);
  }
  return out;
}

}  // namespace study

}  // namespace torslip
