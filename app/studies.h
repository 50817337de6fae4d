// `hybrid-studio reproduce --studies --out DIR`: the two studies of assets/sweeps/
// (docs/studies.md), each a sweep run on every core and merged:
//   design     ki against alpha, hybrid, Case 1 and Case 2 (design_case1.json,
//              design_case2.json): the motor's share of the joint torque per cell;
//   robustness the simulated plant off by up to 30 % in alpha, Lp and ki and a push of
//              random size and time (a seeded Latin hypercube) against the run modes
//              open loop, feedback and MPC (robustness.json): success rate
//              (|theta - theta_des| < 0.01 at the end) and executed cost per mode.
// Writes DIR/NAME/ (each sweep folder with merged.csv, pareto.png, heatmap.png) and
// DIR/studies.md (the tables); a finished study resumes (skips) on a second run.
#pragma once

#include <ostream>
#include <string>

namespace has {

// Throws std::runtime_error (a sweep error, a missing executable) naming the problem.
void run_studies(const std::string& folder, std::ostream& log);

}  // namespace has
