// The polygon checks of the scene reader: a polygon region must be simple and have area.
#pragma once
#include <Eigen/Core>
#include <string>
#include <vector>

#include "yaml_reader.hpp"

namespace torslip::input {

// Refuses (at `list`, the vertices' node, key `key`) a polygon with coinciding neighbours, zero
// area or edges that meet: the grid builder integrates the pressure over its inside, which is
// ill-defined for a polygon that crosses itself.
void check_polygon(const Reader& r, const Node& list, const std::string& key,
                   const std::vector<Eigen::Vector2d>& v);

}  // namespace torslip::input
