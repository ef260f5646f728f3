#include "torslip/run/progress.hpp"

#include <iomanip>
#include <sstream>
#include <string>

namespace torslip {
namespace {

// 4.2 s, 42 s, 7 min 12 s, 2 h 05 min: the precision a waiting user reads.
std::string duration(double s) {
  std::ostringstream o;
  if (s < 10.0) {
    o << std::fixed << std::setprecision(1) << s << " s";
  } else if (s < 60.0) {
    o << static_cast<int>(s + 0.5) << " s";
  } else if (s < 3600.0) {
    const int t = static_cast<int>(s + 0.5);
    o << t / 60 << " min " << t % 60 << " s";
  } else {
    const int t = static_cast<int>(s / 60.0 + 0.5);
    o << t / 60 << " h " << std::setw(2) << std::setfill('0') << t % 60 << " min";
  }
  return o.str();
}

}  // namespace

ProgressLine::ProgressLine(std::ostream& out, bool terminal, std::size_t total_steps, std::size_t segments,
                           double interval)
    : out_(out), terminal_(terminal), total_(total_steps), segments_(segments), interval_(interval) {}

bool ProgressLine::due(bool last, double elapsed) {
  if (terminal_) {
    // Ten redraws a second at most; the last step is drawn too (clear() removes it).
    if (last_ >= 0.0 && elapsed - last_ < 0.1 && !last) return false;
  } else {
    if (last_ < 0.0 && elapsed < interval_) return false;  // a run shorter than the interval stays quiet
    if (last_ >= 0.0 && elapsed - last_ < interval_ && !last) return false;
  }
  last_ = elapsed;
  return true;
}

void ProgressLine::draw(std::ostringstream& line, std::size_t done, std::size_t left, int segment,
                        double elapsed) {
  // The segment's index as the series' column `segment` holds it.
  line << "segment " << segment;
  if (segments_ > 1) line << " (of 0-" << segments_ - 1 << ")";
  line << ", " << duration(elapsed) << " elapsed";
  if (done > 0 && left > 0)
    line << ", about " << duration(elapsed / static_cast<double>(done) * static_cast<double>(left))
         << " left";
  if (terminal_) {
    out_ << '\r' << line.str() << "\x1b[K" << std::flush;
    shown_ = true;
  } else {
    out_ << line.str() << std::endl;
  }
}

void ProgressLine::update(std::size_t done, int segment, double elapsed) {
  const bool last = done >= total_;
  if (!due(last, elapsed)) return;
  std::ostringstream line;
  line << done << " of " << total_ << " steps done, ";
  draw(line, done, last ? 0 : total_ - done, segment, elapsed);
}

void ProgressLine::update(std::size_t done, std::size_t left, long long cycle, long long cycles, int segment,
                          double elapsed) {
  if (!due(left == 0, elapsed)) return;
  std::ostringstream line;
  line << done << " steps done";
  if (left > 0) line << ", about " << left << " to go";
  line << ", cycle " << cycle << " of " << cycles << ", ";
  draw(line, done, left, segment, elapsed);
}

void ProgressLine::clear() {
  if (terminal_ && shown_) out_ << "\r\x1b[K" << std::flush;
  shown_ = false;
}

}  // namespace torslip
