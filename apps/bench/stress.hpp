// `torslip bench --stress`: the stress box's row of docs/PERFORMANCE.md.
#pragma once
#include <ostream>
#include <vector>

namespace torslip::bench {

// The seed paper's spheres on each of `across` elements across the contact, twisted in one step
// to half the largest moment: the tangential step's time beside one step's stress box (the
// contact plus 25 % each side, 32 depths to 1.5 a, body 1), its set-up (FFTW planning) and the
// memory its transforms and record take, as a Markdown table. Returns 0.
int stress_section(const std::vector<int>& across, std::ostream& out);

}  // namespace torslip::bench
