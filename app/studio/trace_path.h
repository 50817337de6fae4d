// The angles a trace of the foot tip needs. The tip moves on one circle about the joint,
// so the angles it has passed form one interval, from the smallest to the largest, and
// the pixels of its path are that arc however often it swung back and forth over it. A
// segment per control step (up to 480 line geoms, each a draw call under software
// rendering), or one per turn (as many as a long trial's wiggles), draws the same
// pixels; this draws a fixed handful, whatever the trial's length.
#pragma once

#include <vector>

namespace has::studio {

// The arc of `thetas` (rad, any order) from its smallest to its largest angle, in
// ascending chords of at most `chord_rad`. A span of at most `rest_rad` (a foot at rest,
// or wiggling in place) is the first angle alone: no segment.
std::vector<double> arc_trace_angles(const std::vector<double>& thetas, double chord_rad,
                                     double rest_rad);

}  // namespace has::studio
