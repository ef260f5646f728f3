// A checkpoint of a run: everything the next step of Simulation::run depends on, so that a run
// resumed from it (Simulation::resume) computes what the run that never stopped does, bit for bit;
// written into and read back from an HDF5 file's /checkpoint group.
//
// This first step covers runs whose next step depends on the tangential state alone: no wear, no
// coupling of the normal and tangential problems, a normal load that does not change
// (Simulation::checkpoint refuses the others, saying so). The program does not write checkpoints
// yet (no output.checkpoint, no --resume).
#pragma once
#include <cstddef>
#include <optional>
#include <string>

#include "torslip/solvers/problem.hpp"

namespace torslip {

struct Checkpoint {
  std::size_t target = 0;    // the next target of the expanded history to step
  std::size_t step = 0;      // the next step's index (the steps recorded so far)
  ContactState state;        // the tangential state after the last step: forces, slips, motion
  double dissipation = 0.0;  // J, so far
};

// Writes `c` as the group /checkpoint of the HDF5 file at `path` (created when it does not exist,
// else opened for writing). The new checkpoint is written whole as /checkpoint_new first, the file
// flushed, and only then does it replace /checkpoint: a process killed during the write leaves
// the previous /checkpoint readable. Throws std::runtime_error naming the file on failure.
void write_checkpoint(const std::string& path, const Checkpoint& c);

// The /checkpoint group of the file at `path`; nullopt when the file has none. Throws
// std::runtime_error naming the file when it cannot be read or the group is incomplete.
std::optional<Checkpoint> read_checkpoint(const std::string& path);

}  // namespace torslip
