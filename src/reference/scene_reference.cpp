#include "torslip/reference/scene_reference.hpp"

#include <cmath>
#include <limits>

#include "torslip/reference/closed_forms.hpp"
#include "torslip/geometry/hertz.hpp"

namespace torslip {

std::optional<SceneReference> scene_reference(const SceneConfig& scene) {
  if (scene.history.control != Control::moment) return std::nullopt;
  SceneReference ref;
  const double G1 = scene.body1.shear_modulus();
  const double G2 = scene.body2.rigid ? std::numeric_limits<double>::infinity() : scene.body2.shear_modulus();
  ref.G_pair = reference::pair_shear_modulus(G1, G2);
  bool hertz = false;
  if (scene.contact.hertz) {
    const HertzConfig& hz = *scene.contact.hertz;
    const HertzSolution hs = hertz_spheres(scene.body1, scene.body2, hz.R1, hz.R2, hz.P);
    ref.a = hs.a;
    ref.P = hz.P;
    ref.p0 = hs.p0;
    if (!scene.friction) return std::nullopt;
    ref.f = *scene.friction;
    hertz = true;
  } else {
    if (scene.contact.regions.size() != 1) return std::nullopt;
    const RegionConfig& r = scene.contact.regions[0];
    if (r.shape != Shape::circle) return std::nullopt;
    ref.a = r.radius;
    ref.p0 = r.pressure.value;
    hertz = r.pressure.kind == PressureConfig::Kind::hertz;
    ref.P = hertz ? 2.0 / 3.0 * M_PI * ref.a * ref.a * ref.p0 : M_PI * ref.a * ref.a * ref.p0;
    if (r.friction) ref.f = *r.friction;
    else if (scene.friction) ref.f = *scene.friction;
    else return std::nullopt;
  }
  const double a = ref.a, P = ref.P, f = ref.f, G = ref.G_pair;
  if (hertz) {
    ref.name = "Lubkin (Hertz pressure)";
    ref.max_moment = reference::lubkin_max_moment(f, P, a);
    ref.virgin_twist = [=](double M) { return reference::lubkin_twist(M, f, P, a, G); };
    ref.stick_radius = [=](double M) { return reference::lubkin_stick_radius(std::abs(M), f, P, a); };
    ref.traction = [=](double r, double c) { return reference::lubkin_traction(r, c, f, P, a); };
  } else {
    ref.name = "uniform pressure";
    ref.max_moment = reference::uniform_max_moment(f, P, a);
    ref.virgin_twist = [=](double M) { return reference::uniform_twist(M, f, P, a, G); };
    ref.stick_radius = [=](double M) { return reference::uniform_stick_radius(std::abs(M), f, P, a); };
    ref.traction = nullptr;  // no closed form for the stick-disc traction is implemented
  }
  return ref;
}

std::vector<double> reference_twists(const SceneReference& ref, const std::vector<double>& moments) {
  reference::MasingMemory memory(ref.virgin_twist);
  std::vector<double> out;
  out.reserve(moments.size());
  for (double M : moments) out.push_back(memory.twist(M));
  return out;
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
