// `hybrid-studio record` and `hybrid-studio screenshot`: plan a scenario, run the plan
// on the MuJoCo plant (run mode, disturbance and mismatch from the scenario's run
// settings) and draw it headlessly through OSMesa: an H.264 MP4 (with the executed
// trajectory as CSV beside it) or one PNG.
#pragma once

#include <ostream>
#include <string>

#include "scenario/scenario.h"

namespace has {

// Writes `video_path` (.mp4) and the executed trajectory beside it (same name, .csv).
// Progress goes to `progress` as a bar. Throws OutputError, RenderError, ModelError.
void record_video(const Scenario& scenario, const std::string& video_path, std::ostream& progress);

// Writes a PNG of the scene at the scenario's run time_s (0: the start).
void take_screenshot(const Scenario& scenario, const std::string& png_path);

}  // namespace has
