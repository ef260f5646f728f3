#include "run_report.hpp"

#include <iomanip>

namespace torslip {

bool every_element_slips(const ContactState& state) {
  return state.slip.size() > 0 && (state.slip.array() != 0).all();
}

RunReport::RunReport(const SceneConfig& scene, const RunOptions& options, std::ostream& log,
                     std::size_t steps)
    : log_(log), quiet_(options.quiet), twist_(scene.history.control == Control::twist) {
  if (options.progress && !options.quiet)
    progress_.emplace(*options.progress, options.terminal, steps, scene.history.segments.size(),
                      options.progress_interval);
}

void RunReport::step(const StepData& d, bool gross_slip) {
  if (twist_ && gross_slip != in_gross_slip_ && !quiet_) {
    if (progress_) progress_->clear();  // the log line goes where the progress line stood
    const ContactState& s = *d.state;
    log_ << std::setprecision(6) << "  step " << d.index << " (segment " << d.target.segment << ", twist "
         << s.motion.twist << " rad, M = " << s.M << " N*m): the contact "
         << (gross_slip ? "entered gross slip (every element slips)" : "left gross slip") << "\n";
  }
  in_gross_slip_ = gross_slip;
  if (!progress_) return;
  const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  // A wear run's jumped cycles are not steps to solve: its estimate of the steps still to solve.
  if (d.wear)
    progress_->update(d.index + 1, d.steps_left, d.cycle, d.cycles, d.target.segment, elapsed);
  else
    progress_->update(d.index + 1, d.target.segment, elapsed);
}

void RunReport::finish() {
  if (progress_) progress_->clear();
}

}  // namespace torslip
