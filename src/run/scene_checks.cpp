#include "torslip/run/scene_checks.hpp"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>

#include "torslip/errors.hpp"
#include "torslip/geometry/hertz.hpp"

namespace torslip {
namespace {

// The text of an InputError at that place, without throwing it.
std::string at(const Mark& mark, const std::string& key, const std::string& what) {
  return InputError(mark, key, what).what();
}

void check_hertz_size(const SceneConfig& scene, std::vector<std::string>& out) {
  if (!scene.contact.hertz) return;
  const HertzConfig& h = *scene.contact.hertz;
  const HertzSolution s = hertz_spheres(scene.body1, scene.body2, h.R1, h.R2, h.P);
  const double ratio = s.a / s.R;
  if (!(ratio > hertz_max_a_over_R)) return;
  std::ostringstream m;
  m << std::setprecision(3) << "the Hertz contact radius a = " << s.a << " m is " << ratio
    << " of the effective radius R = " << s.R << " m; Hertz theory assumes a/R small (below "
    << hertz_max_a_over_R << "): are the moduli in Pa?";
  out.push_back(at(h.mark, "contact.hertz", m.str()));
}

void check_region_resolution(const SceneConfig& scene, const ContactGrid& grid,
                             std::vector<std::string>& out) {
  if (grid.ix.size() == 0 || grid.r_inner.size() > 0) return;  // the ring path resolves the radius
  const int regions = static_cast<int>(grid.region_area.size());
  std::vector<int> lo_x(regions, 1 << 30), hi_x(regions, -(1 << 30)), lo_y = lo_x, hi_y = hi_x;
  for (int k = 0; k < grid.size(); ++k) {
    const int r = grid.region[k];
    lo_x[r] = std::min(lo_x[r], grid.ix[k]), hi_x[r] = std::max(hi_x[r], grid.ix[k]);
    lo_y[r] = std::min(lo_y[r], grid.iy[k]), hi_y[r] = std::max(hi_y[r], grid.iy[k]);
  }
  for (int r = 0; r < regions; ++r) {
    if (hi_x[r] < lo_x[r]) continue;
    const int across = std::max(hi_x[r] - lo_x[r], hi_y[r] - lo_y[r]) + 1;
    if (across >= min_elements_across) continue;
    std::ostringstream m;
    m << "region " << r << " is " << across << " element" << (across == 1 ? "" : "s")
      << " across; fewer than about " << min_elements_across
      << " leave its stick and slip zones unresolved (a finer grid.h or a larger grid.n)";
    out.push_back(at(scene.grid.mark, "grid", m.str()));
  }
}

// The largest step within targets[first, last), from the value before `first`.
double largest_step(const std::vector<Target>& t, std::size_t first, std::size_t last) {
  double s = 0.0;
  for (std::size_t i = first + 1; i < last; ++i) s = std::max(s, std::abs(t[i].value - t[i - 1].value));
  return s;
}

void check_segment_jumps(const SceneConfig& scene, const std::vector<Target>& t,
                         std::vector<std::string>& out) {
  std::size_t begin = 0, prev_begin = 0;
  for (std::size_t i = 0; i <= t.size(); ++i) {
    if (i < t.size() && t[i].segment == t[begin].segment) continue;
    // targets[begin, i) is one segment.
    if (begin > 0) {
      const double jump = std::abs(t[begin].value - t[begin - 1].value);
      const double typical = std::max(largest_step(t, begin, i), largest_step(t, prev_begin, begin));
      if (typical > 0.0 && jump > 2.0 * typical) {
        const int s = t[begin].segment;
        std::ostringstream m;
        m << std::setprecision(6) << "its first step jumps from " << t[begin - 1].value << " to "
          << t[begin].value << ", " << jump / typical
          << " times the largest step within it and the segment before (a cycle starts at its mean: "
             "ramp to the mean first, or give the cycle the current value as its mean)";
        out.push_back(
            at(scene.history.segments[s].mark, "history.segments[" + std::to_string(s) + "]", m.str()));
      }
    }
    prev_begin = begin;
    begin = i;
  }
}

}  // namespace

std::vector<std::string> scene_warnings(const SceneConfig& scene, const ContactGrid& grid,
                                        const std::vector<Target>& targets) {
  std::vector<std::string> out;
  check_hertz_size(scene, out);
  check_region_resolution(scene, grid, out);
  check_segment_jumps(scene, targets, out);
  return out;
}

std::optional<std::string> beyond_capacity(const SceneConfig& scene, const std::vector<Target>& targets,
                                           double max_moment) {
  if (scene.history.control != Control::moment) return std::nullopt;
  for (std::size_t i = 0; i < targets.size(); ++i) {
    if (std::abs(targets[i].value) < max_moment) continue;
    const int s = targets[i].segment;
    std::ostringstream m;
    m << std::setprecision(6) << "step " << i << " (segment " << s << ") asks for M = " << targets[i].value
      << " N*m, at or beyond the largest moment the contact can carry, " << max_moment
      << " N*m: the run will stop there with gross slip (exit 3); to follow the contact through gross "
         "slip, drive it by the twist (history.control: twist)";
    return at(scene.history.segments[s].mark, "history.segments[" + std::to_string(s) + "]", m.str());
  }
  return std::nullopt;
}

}  // namespace torslip
