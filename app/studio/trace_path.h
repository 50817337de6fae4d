// The angles a trace of the foot tip needs. The tip moves on a circle about the joint,
// so its path is the arc it sweeps, back and forth: a line through the angles it turns
// at, with chords short enough to follow the arc, draws the same pixels as a segment
// per control step. Under software rendering every segment is a draw call with its own
// state changes (about 5 us each; 480 of them cost 2 to 3 ms of a frame, measured).
#pragma once

#include <vector>

namespace has::studio {

// The vertices of the trace of `thetas` (rad, in time order): the first angle, every
// angle where the motion turns back by more than `turn_rad` (smaller wiggles are not
// turns), an angle at least every `chord_rad` of monotone travel, and the farthest
// angle of the last leg. Every input angle lies on a drawn segment, up to `turn_rad`.
std::vector<double> arc_trace_angles(const std::vector<double>& thetas, double chord_rad,
                                     double turn_rad);

}  // namespace has::studio
