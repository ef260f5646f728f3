// `torslip study`: the options checked against the scene before the first run, then the path that
// fits the scene.
#include "common.hpp"
#include "references.hpp"
#include "torslip/reference/scene_reference.hpp"

namespace torslip {

int run_study(const SceneConfig& base, const StudyOptions& opt, std::ostream& log, std::ostream& err) {
  // The closed-form table of the moment channel: torsion alone, at a constant load.
  const bool closed_form =
      !base.history.tangential && !base.history.varying_load && scene_reference(base).has_value();
  try {
    check_study_options(opt);
    study::check_solvers_fit(base, opt);
    if (!closed_form && !study::twist_control_reference(base) && !study::tangential_closed_form(base) &&
        opt.grids.size() < 3)
      throw StudyOptionError(
          "option --grids: the scene has no closed-form solution, so its errors are measured "
          "against the Richardson limit of the three finest grids: give at least three grids");
  } catch (const StudyOptionError& e) {
    err << "torslip study: " << e.what() << "\n";
    return exit_bad_input;
  }
  // A scene under moment control with a closed form keeps the table of docs/VALIDATION.md.
  return closed_form ? study::closed_form_study(base, opt, log, err)
                     : study::any_scene_study(base, opt, log, err);
}

}  // namespace torslip
