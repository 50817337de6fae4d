#include "app/tracking_study_figure.h"

#include <cmath>
#include <stdexcept>

namespace has {
namespace {

const char* set_style(ActuatorSet set) {
  switch (set) {
    case ActuatorSet::kMotorOnly: return "{x0072B2}";
    case ActuatorSet::kPneumaticOnly: return "{x009E73}";
    case ActuatorSet::kHybrid: return "{xD55E00}";
  }
  return "k";
}

// A line through the points and the points themselves, so that each run shows.
void add_curve(plot::Panel* panel, const std::string& label, const std::string& colour,
               const std::vector<double>& x, const std::vector<double>& y) {
  if (x.empty()) return;
  panel->series.push_back({label, x, y, colour + "-2"});
  plot::Series points{"", x, y, colour};
  points.points = true;
  panel->series.push_back(points);
}

}  // namespace

plot::Figure tracking_study_figure(const std::vector<TrackingStudyRun>& runs, double amplitude) {
  if (runs.empty()) throw std::runtime_error("tracking study figure: no runs");
  plot::Panel rms;
  rms.title = "RMS tracking error";
  rms.x_label = "log10 f [Hz]";
  rms.y_label = "RMS error [rad]";
  double f_low = runs.front().frequency_hz, f_high = f_low;
  for (ActuatorSet set : {ActuatorSet::kMotorOnly, ActuatorSet::kPneumaticOnly, ActuatorSet::kHybrid}) {
    std::vector<double> x, y;
    for (const TrackingStudyRun& r : runs) {
      f_low = std::min(f_low, r.frequency_hz);
      f_high = std::max(f_high, r.frequency_hz);
      if (r.set != set) continue;
      x.push_back(std::log10(r.frequency_hz));
      y.push_back(r.rms_theta);
    }
    add_curve(&rms, std::string(to_string(set)), set_style(set), x, y);
  }
  const double still = amplitude / std::sqrt(2.0);
  rms.series.push_back({"A / sqrt 2 (not moving)", {std::log10(f_low), std::log10(f_high)}, {still, still}, "k|2"});

  plot::Panel share;
  share.title = "Hybrid: the motor's share of the torque power";
  share.x_label = "log10 f [Hz]";
  share.y_label = "motor share";
  share.y_range = plot::Range{-0.05, 1.05};
  std::vector<double> x_f, y_f, x_v, y_v;
  for (const TrackingStudyRun& r : runs) {
    if (r.set != ActuatorSet::kHybrid) continue;
    if (r.motor_share_at_f) x_f.push_back(std::log10(r.frequency_hz)), y_f.push_back(*r.motor_share_at_f);
    if (r.motor_share_varying) x_v.push_back(std::log10(r.frequency_hz)), y_v.push_back(*r.motor_share_varying);
  }
  add_curve(&share, "in the octave around f", "{xD55E00}", x_f, y_f);
  add_curve(&share, "of the varying torque", "{xCC79A7}", x_v, y_v);

  plot::Figure fig;
  fig.width = 1200;
  fig.height = 1000;
  fig.rows = 2;
  fig.title = "Tracking sines: motor, pneumatic, hybrid";
  fig.panels = {rms, share};
  return fig;
}

void write_tracking_study_figure(const std::vector<TrackingStudyRun>& runs, double amplitude,
                                 const std::string& path) {
  plot::write_png(tracking_study_figure(runs, amplitude), path);
}

}  // namespace has
