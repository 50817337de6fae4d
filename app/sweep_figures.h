// The figures of `hybrid-studio merge` (plot/, MathGL: hence in hybrid-studio-gui):
//   the Pareto front of energy against accuracy: two panels, Um and Ua against the
//   terminal error (log10 |theta_N - theta_des|), each case a point coloured by one
//   axis, the non-dominated cases joined by a black line;
//   a heat map of the cost over two numeric axes (each cell the cheapest case with
//   those two values, grey where no case succeeded).
#pragma once

#include <string>

#include "sweep/merge_table.h"

namespace has {

// Writes the PNG; throws std::runtime_error naming the problem (e.g. no successful
// case) or the path.
void write_pareto_png(const sweep::MergedSweep& sweep, const std::string& colour_axis, const std::string& path);

// Empty when written; otherwise why no heat map is possible (fewer than two values
// on an axis, an axis that is not numeric, no successful case) and nothing is written.
std::string write_heat_map_png(const sweep::MergedSweep& sweep, const std::string& x_axis,
                               const std::string& y_axis, const std::string& path);

// The pairs (x, y) of `points` that no other point beats in both (smaller is
// better), sorted by x.
std::vector<std::pair<double, double>> pareto_front(std::vector<std::pair<double, double>> points);

}  // namespace has
