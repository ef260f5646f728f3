#include "torslip/run/progress.hpp"

#include <iomanip>
#include <sstream>

namespace torslip {
namespace {

std::string seconds(double s) {
  std::ostringstream o;
  o << std::fixed << std::setprecision(s < 10 ? 1 : 0) << s << " s";
  return o.str();
}

}  // namespace

ProgressLine::ProgressLine(std::ostream& out, bool terminal, std::size_t total_steps, double interval)
    : out_(out), terminal_(terminal), total_(total_steps), interval_(interval) {}

void ProgressLine::update(std::size_t done, int segment, double elapsed) {
  const double due = terminal_ ? 0.1 : interval_;
  if (last_ >= 0.0 && elapsed - last_ < due && done < total_) return;
  if (!terminal_ && last_ < 0.0 && elapsed < interval_ && done < total_) return;  // short runs stay quiet
  last_ = elapsed;
  std::ostringstream line;
  line << "step " << done << " of " << total_ << " (segment " << segment << "), " << seconds(elapsed)
       << " elapsed";
  if (done > 0 && done < total_)
    line << ", about " << seconds(elapsed / static_cast<double>(done) * static_cast<double>(total_ - done))
         << " left";
  if (terminal_)
    out_ << '\r' << line.str() << "\x1b[K" << std::flush;
  else
    out_ << line.str() << std::endl;
  shown_ = true;
}

void ProgressLine::finish() {
  if (terminal_ && shown_) out_ << "\r\x1b[K" << std::flush;
  shown_ = false;
}

}  // namespace torslip
