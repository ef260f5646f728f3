#include "torslip/reference/scene_reference.hpp"

#include <cmath>
#include <limits>
#include <optional>
#include <utility>

#include "torslip/geometry/hertz.hpp"
#include "torslip/reference/closed_forms.hpp"

namespace torslip {

namespace {

// 1/E* = Σ (1 − ν_i²)/E_i over the bodies that deform (Hertz theory's contact modulus).
double contact_modulus(const BodyConfig& b1, const BodyConfig& b2) {
  double c = 0.0;
  for (const BodyConfig* b : {&b1, &b2})
    if (!b->rigid) c += (1.0 - b->nu * b->nu) / b->E;
  return 1.0 / c;
}

void set_lubkin(SceneReference& ref) {
  const double a = ref.a, P = ref.P, f = ref.f, G = ref.G_pair, p0 = ref.p0;
  ref.name = "Lubkin (Hertz pressure)";
  ref.max_moment = reference::lubkin_max_moment(f, P, a);
  ref.virgin_twist = [=](double M) { return reference::lubkin_twist(M, f, P, a, G); };
  ref.virgin_moment = [=](double g) { return reference::lubkin_moment_at_twist(g, f, P, a, G); };
  ref.stick_radius = [=](double M) { return reference::lubkin_stick_radius(std::abs(M), f, P, a); };
  ref.stick_radius_at_twist = [=](double g) {
    return reference::lubkin_stick_radius_at_twist(g, f, P, a, G);
  };
  ref.moment_at_stick_radius = [=](double c) { return reference::lubkin_moment(c, f, P, a); };
  ref.cycle_dissipation = [=](double c) { return reference::lubkin_cycle_dissipation(c, f, P, a, G); };
  ref.pressure = [=](double r) { return std::abs(r) < a ? p0 * std::sqrt((a - r) * (a + r)) / a : 0.0; };
  ref.traction = [=](double r, double c) { return reference::lubkin_traction(r, c, f, P, a); };
}

void set_uniform(SceneReference& ref) {
  const double a = ref.a, P = ref.P, f = ref.f, G = ref.G_pair, p = ref.p0;
  ref.name = "uniform pressure";
  ref.max_moment = reference::uniform_max_moment(f, P, a);
  ref.virgin_twist = [=](double M) { return reference::uniform_twist(M, f, P, a, G); };
  ref.virgin_moment = [=](double g) { return reference::uniform_moment_at_twist(g, f, P, a, G); };
  ref.stick_radius = [=](double M) { return reference::uniform_stick_radius(std::abs(M), f, P, a); };
  ref.stick_radius_at_twist = [=](double g) {
    return reference::uniform_stick_radius_at_twist(g, f, P, a, G);
  };
  ref.moment_at_stick_radius = [=](double c) { return reference::uniform_moment(c, f, P, a); };
  ref.cycle_dissipation = [=](double c) { return reference::uniform_cycle_dissipation(c, f, P, a, G); };
  ref.pressure = [=](double r) { return std::abs(r) <= a ? p : 0.0; };
  ref.traction = nullptr;  // `torslip study` measures the traction against Lubkin's only
}

// The virgin traction of either pressure at radius r for stick radius c.
double virgin_traction(const SceneReference& ref, double r, double c) {
  return ref.hertz ? reference::lubkin_traction(r, c, ref.f, ref.P, ref.a)
                   : reference::uniform_traction(r, c, ref.f, ref.P, ref.a);
}

}  // namespace

namespace {

// A profile contact of two spheres (or a sphere on a flat) without height maps or roughness is
// Hertz's: its radii (infinity for a flat), else none.
std::optional<std::pair<double, double>> profile_spheres(const ProfileConfig& p) {
  auto radius = [](const BodyShapeConfig& b) -> std::optional<double> {
    if (b.height_map || b.rough) return std::nullopt;
    if (b.kind == BodyShapeConfig::Kind::sphere) return b.R;
    if (b.kind == BodyShapeConfig::Kind::flat) return std::numeric_limits<double>::infinity();
    return std::nullopt;
  };
  const auto R1 = radius(p.body1), R2 = radius(p.body2);
  if (!R1 || !R2 || (std::isinf(*R1) && std::isinf(*R2))) return std::nullopt;
  return std::make_pair(*R1, *R2);
}

}  // namespace

std::optional<SceneReference> contact_reference(const SceneConfig& scene) {
  SceneReference ref;
  const double G1 = scene.body1.shear_modulus();
  const double G2 = scene.body2.rigid ? std::numeric_limits<double>::infinity() : scene.body2.shear_modulus();
  ref.G_pair = reference::pair_shear_modulus(G1, G2);
  ref.E_star = contact_modulus(scene.body1, scene.body2);
  if (scene.contact.profile) {
    const auto radii = profile_spheres(*scene.contact.profile);
    if (!radii || !scene.friction) return std::nullopt;
    const double P = scene.contact.profile->P;
    const HertzSolution hs = hertz_spheres(scene.body1, scene.body2, radii->first, radii->second, P);
    ref.a = hs.a;
    ref.P = P;
    ref.p0 = hs.p0;
    ref.f = *scene.friction;
    ref.hertz = true;
  } else if (scene.contact.hertz) {
    const HertzConfig& hz = *scene.contact.hertz;
    const HertzSolution hs = hertz_spheres(scene.body1, scene.body2, hz.R1, hz.R2, hz.P);
    ref.a = hs.a;
    ref.P = hz.P;
    ref.p0 = hs.p0;
    if (!scene.friction) return std::nullopt;
    ref.f = *scene.friction;
    ref.hertz = true;
  } else {
    if (scene.contact.regions.size() != 1) return std::nullopt;
    const RegionConfig& r = scene.contact.regions[0];
    if (r.shape != Shape::circle) return std::nullopt;
    ref.a = r.radius;
    ref.p0 = r.pressure.value;
    ref.centre = r.center;
    ref.hertz = r.pressure.kind == PressureConfig::Kind::hertz;
    ref.P = ref.hertz ? 2.0 / 3.0 * M_PI * ref.a * ref.a * ref.p0 : M_PI * ref.a * ref.a * ref.p0;
    if (r.friction)
      ref.f = *r.friction;
    else if (scene.friction)
      ref.f = *scene.friction;
    else
      return std::nullopt;
  }
  if (ref.hertz)
    set_lubkin(ref);
  else
    set_uniform(ref);
  return ref;
}

std::optional<SceneReference> scene_reference(const SceneConfig& scene) {
  if (scene.history.control != Control::moment) return std::nullopt;
  return contact_reference(scene);
}

std::vector<double> reference_twists(const SceneReference& ref, const std::vector<double>& moments) {
  reference::MasingMemory memory(ref.virgin_twist);
  std::vector<double> out;
  out.reserve(moments.size());
  for (double M : moments) out.push_back(memory.twist(M));
  return out;
}

// The newest branch's stick radius is the virgin one of its half-span (of |x| before a reversal).
ReferencePath reference_path(const SceneReference& ref, Control control, const std::vector<double>& values) {
  const bool moment = control == Control::moment;
  reference::MasingMemory memory(moment ? ref.virgin_twist : ref.virgin_moment);
  ReferencePath out;
  for (double x : values) {
    const double response = memory.twist(x);
    const std::vector<double> turns = memory.turning_points();
    const double u = turns.empty() ? std::abs(x) : 0.5 * std::abs(x - turns.back());
    out.M.push_back(moment ? x : response);
    out.twist.push_back(moment ? response : x);
    out.stick_radius.push_back(moment ? ref.stick_radius(u) : ref.stick_radius_at_twist(u));
    out.reversed = out.reversed || !turns.empty();
  }
  return out;
}

// τ = sign(x_1) τ_v(|x_1|) + Σ 2 sign(x_{i+1} − x_i) τ_v(|x_{i+1} − x_i|/2) over the remembered
// turning points x_1 … and the last value, τ_v the virgin traction of that moment (or twist).
std::vector<double> reference_traction(const SceneReference& ref, Control control,
                                       const std::vector<double>& values, const std::vector<double>& radii) {
  const bool moment = control == Control::moment;
  reference::MasingMemory memory(moment ? ref.virgin_twist : ref.virgin_moment);
  for (double x : values) memory.twist(x);
  std::vector<double> points = memory.turning_points();
  if (!values.empty()) points.push_back(values.back());
  std::vector<double> tau(radii.size(), 0.0);
  for (std::size_t i = 0; i < points.size(); ++i) {
    const double span = i == 0 ? points[0] : points[i] - points[i - 1];
    const double u = i == 0 ? std::abs(span) : 0.5 * std::abs(span),
                 k = (i == 0 ? 1.0 : 2.0) * (span < 0 ? -1.0 : 1.0);
    if (!(u > 0.0)) continue;
    const double c = moment ? ref.stick_radius(u) : ref.stick_radius_at_twist(u);
    for (std::size_t j = 0; j < radii.size(); ++j) tau[j] += k * virgin_traction(ref, radii[j], c);
  }
  return tau;
}

bool monotonic(const std::vector<double>& moments) {
  double last = 0.0;
  for (double M : moments) {
    if (std::abs(M) < std::abs(last) || M * last < 0.0) return false;
    last = M;
  }
  return true;
}

}  // namespace torslip
