// `hybrid-studio figure PLAN_DIR [--out FILE.png]`: the tracking figure of a plan
// folder (app/plan_folder.h), drawn from its files alone: the reference and the
// planned angle, the two torques over time, their spectra on log axes. `plan` runs it
// as a child process for a tracking scenario once the plan's files are written.
#pragma once

#include <string>

namespace has {

// Draws into `out`, or PLAN_DIR/tracking.png when `out` is empty, whole or not at all
// (plot::write_png); returns the path written. Throws PlanFolderError naming the file
// at fault, or std::runtime_error when the PNG cannot be written.
std::string draw_plan_figure(const std::string& folder, const std::string& out);

}  // namespace has
