// `torslip bench --wear`: the fretting-wear row of docs/PERFORMANCE.md.
#pragma once
#include <ostream>

namespace torslip::bench {

// The partial-slip torsion scene of configs/wear_torsion_partial_slip.yaml on `across` elements
// across the contact for `cycles` cycles, in a child process: wall time, steps stepped, peak
// memory, as a Markdown table; then the scar after 10^4 cycles as max_depth_step (the largest
// jump) is halved (docs/VALIDATION.md). Returns 0, or 2 where the run failed.
int wear_section(int across, long long cycles, std::ostream& out);

}  // namespace torslip::bench
