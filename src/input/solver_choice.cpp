// The solver-choice policy (torslip/input/solver_choice.hpp).
#include "torslip/input/solver_choice.hpp"

namespace torslip {

std::string axisymmetric_contact_obstacle(const SceneConfig& scene) {
  if (scene.contact.hertz) return "";
  if (scene.contact.profile)
    return "the contact is given by surface profiles (its pressure is solved on the 2D grid)";
  const auto& regions = scene.contact.regions;
  if (regions.size() != 1)
    return "the contact has " + std::to_string(regions.size()) + " regions, not one circle";
  const char* shapes[] = {"circle", "ellipse", "rectangle", "polygon"};
  if (regions[0].shape != Shape::circle)
    return std::string("the contact is a ") + shapes[static_cast<int>(regions[0].shape)] + ", not a circle";
  return "";  // a circle takes uniform or Hertz pressure only, both axisymmetric
}

Method resolved_method(const SceneConfig& scene) {
  const SolverConfig& s = scene.solver;
  if (s.rings > max_rings)  // the scene file refuses it; a study's --grids may ask for it
    throw InputError(
        s.rings_mark, "solver.rings",
        "must be between 2 and " + std::to_string(max_rings) + ", got " + std::to_string(s.rings));
  const bool fields = scene.output.any_field();
  const std::string contact = axisymmetric_contact_obstacle(scene);
  // Torsion with a normal load that changes stays axisymmetric (rings of the largest contact);
  // the x and y channels need the 2D grid, and the seed paper's method a constant load.
  const bool tangential = scene.history.tangential;
  const bool paper = s.method == Method::paper_lp || s.method == Method::paper_nlp;
  if ((tangential && s.method == Method::axisym) || (paper && (tangential || scene.history.varying_load)))
    throw InputError(
        s.method_mark, "solver.method",
        std::string(method_words[static_cast<int>(s.method)]) +
            (paper ? " carries the twisting moment alone (the seed paper's method has no net "
                     "tangential force)"
                   : " solves torsion in rings, which have no net tangential force or translation") +
            ", but the history drives the x or y channel (Fx, Fy, dx, dy)" +
            (paper ? std::string(" or changes the normal load P") : std::string()) +
            "; use method: cone (or auto), which solves every channel on the 2D grid");
  if (s.method == Method::axisym) {
    if (!contact.empty())
      throw InputError(s.method_mark, "solver.method",
                       "axisym solves one circle with an axisymmetric pressure in rings (contact.hertz, or a "
                       "single circle region with uniform or Hertz pressure), but " +
                           contact + "; use method: cone (or auto) for this contact");
    if (scene.stress)
      throw InputError(s.method_mark, "solver.method",
                       "axisym solves in rings, which carry no lattice of squares for the stress field "
                       "(stress); use method: cone (or auto)");
    if (s.operator_kind != OperatorKind::automatic)
      throw InputError(s.operator_mark, "solver.operator",
                       "method axisym has no influence operator to choose (the rings have their own "
                       "matrix); leave operator out, or use method: cone for the 2D grid");
    return Method::axisym;
  }
  Method m = s.method;
  std::string why_not;  // why auto keeps the 2D grid
  if (m == Method::automatic) {
    why_not = !contact.empty() ? contact
              : tangential     ? std::string("its history drives the x or y channel")
              : fields         ? std::string("it asks for fields in output.fields")
              : scene.stress   ? std::string("it asks for the stress field (stress)")
              : s.operator_kind != OperatorKind::automatic ? std::string("it sets solver.operator")
                                                           : std::string();
    m = why_not.empty() ? Method::axisym : Method::cone;
  }
  if (m != Method::axisym && s.rings > 0)
    throw InputError(
        s.rings_mark, "solver.rings",
        "rings apply to the axisymmetric ring path, which this scene does not take (" +
            (why_not.empty() ? "solver.method is " + std::string(method_words[static_cast<int>(m)])
                             : why_not) +
            "); leave rings out, or see solver.method: axisym in docs/SCENE.md");
  return m;
}

}  // namespace torslip
