// The /stress group of a run's file (docs/OUTPUT.md, "/stress"): each body's box of points, the
// depths, the steps, the six stress components and von Mises' stress.
#pragma once
#include <string>

#include "torslip/stress/subsurface.hpp"

namespace torslip {

// Opens the closed HDF5 file at `path` (created when `create` and it does not exist) and writes
// /stress/body1 and/or /stress/body2, replacing a /stress group it holds. Throws
// std::runtime_error ("cannot write <path>: ...") when HDF5 fails.
void write_stress_group(const std::string& path, const StressRecord& record, bool create = false);

}  // namespace torslip
