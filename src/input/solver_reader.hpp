// The solver section of the scene file: method, operator, tolerances, the cone solver's options and
// the coupling of dissimilar bodies (docs/SCENE.md, "solver").
#pragma once
#include "torslip/input/scene.hpp"
#include "yaml_reader.hpp"

namespace torslip::input {

void read_solver(const Reader& r, const Node& n, SolverConfig& solver);

}  // namespace torslip::input
