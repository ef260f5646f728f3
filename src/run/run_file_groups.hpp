// The run file's groups and attributes beyond the series and fields, written when the file is
// opened: the numeric root attributes, the history files as read (/records) and a coupled run's
// normal loading stage (/loading) (run_scene's helpers, not part of the library's API).
#pragma once
#include <string>
#include <vector>

#include "torslip/input/scene.hpp"
#include "torslip/output/recorders.hpp"
#include "torslip/run/simulation.hpp"

namespace torslip {

// max_moment (float64, N*m), setup_time (float64, s), elements (int64: the grid's elements, or
// rings), rings (int64), a coupled run's dundurs_beta (float64), and a wear run's law, coefficient,
// share and depth step.
void write_number_attributes(Hdf5Recorder& hdf5, const Simulation& sim);
// /records/<k> for the k-th file segment of the scene in the order written (inside a repeat: once):
// `value` (the torsion column, N*m or rad, where the file gives it), the side channels a `columns:`
// map names (Fx or dx, Fy or dy, P, each with a `column` attribute), `time` where given.
void write_records(Hdf5Recorder& hdf5, const HistoryConfig& history);
// /loading/<column>: one value per loading step of a coupled run (nothing without a coupling).
void write_loading(Hdf5Recorder& hdf5, const Simulation& sim);

}  // namespace torslip
