// The bench's combined-load table: steps of the seed paper's spheres with a tangential force
// beside the moment against the same steps under the moment alone, in one run.
#pragma once
#include <ostream>

namespace torslip::bench {

// Rows on the n-across grid (n = 300: about 70 700 elements), each in a child process of its own.
void channels_section(int n, std::ostream& out);

}  // namespace torslip::bench
