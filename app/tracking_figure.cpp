#include "app/tracking_figure.h"

#include <algorithm>
#include <cmath>

#include "analysis/series_check.h"

namespace has {
namespace {

void check_series(const TrackingSeries& s) {
  analysis::check_sample_time(s.dt);
  analysis::check_series(s.theta, "theta", 2);
  analysis::check_same_length(s.theta, "theta", s.reference, "reference");
  analysis::check_same_length(s.theta, "theta", s.torques.tau_a, "tau_a");
  analysis::check_same_length(s.theta, "theta", s.torques.tau_m, "tau_m");
  analysis::check_series(s.reference, "reference", 2);
  analysis::check_series(s.torques.tau_a, "tau_a", 2);
  analysis::check_series(s.torques.tau_m, "tau_m", 2);
}

plot::Series over_time(const std::string& label, const std::vector<double>& y, double dt,
                       const std::string& style) {
  plot::Series s{label, {}, y, style};
  for (std::size_t k = 0; k < y.size(); ++k) s.x.push_back(double(k) * dt);
  return s;
}

plot::Series log_spectrum(const std::string& label, const analysis::TorqueSpectra& s,
                          const std::vector<double>& power, double floor, const std::string& style) {
  plot::Series out{label, {}, {}, style};
  for (std::size_t k = 1; k < power.size(); ++k) {
    out.x.push_back(std::log10(s.frequency[k]));
    out.y.push_back(std::log10(std::max(power[k], floor)));
  }
  return out;
}

plot::Panel spectrum_panel(const PlanSpectra& p) {
  const analysis::TorqueSpectra& s = p.spectra;
  const double floor = log_plot_floor(s);
  plot::Panel panel;
  panel.title = std::string("Torque power spectra (") + analysis::to_string(s.window) + " window)";
  panel.x_label = "log10 f [Hz]";
  panel.y_label = "log10 power [N^2 m^2]";
  panel.series.push_back(log_spectrum("tau_a (muscles)", s, s.power_a, floor, "{xD55E00}-2"));
  panel.series.push_back(log_spectrum("tau_m (motor)", s, s.power_m, floor, "{x009E73}-2"));
  if (p.crossover.frequency_hz && *p.crossover.frequency_hz > 0.0) {
    const double x = std::log10(*p.crossover.frequency_hz);
    const double top = std::log10(floor / analysis::kNegligiblePower);
    panel.series.push_back({"crossover", {x, x}, {std::log10(floor), top}, "k|2"});
  }
  return panel;
}

}  // namespace

plot::Figure tracking_figure(const TrackingSeries& series, const PlanSpectra& spectra,
                             const std::string& title) {
  check_series(series);
  plot::Figure fig;
  fig.width = 1200;
  fig.height = 1300;
  fig.rows = 3;
  fig.title = title;
  plot::Panel angle;
  angle.title = "Angle";
  angle.x_label = "t [s]";
  angle.y_label = "theta [rad]";
  angle.series.push_back(over_time("reference", series.reference, series.dt, "k|2"));
  angle.series.push_back(over_time("theta", series.theta, series.dt, "{x0072B2}-2"));
  plot::Panel torque;
  torque.title = "Torques";
  torque.x_label = "t [s]";
  torque.y_label = "torque [N m]";
  torque.series.push_back(over_time("tau_a (muscles)", series.torques.tau_a, series.dt, "{xD55E00}-2"));
  torque.series.push_back(over_time("tau_m (motor)", series.torques.tau_m, series.dt, "{x009E73}-2"));
  fig.panels = {angle, torque, spectrum_panel(spectra)};
  return fig;
}

void write_tracking_figure(const std::string& path, const TrackingSeries& series,
                           const PlanSpectra& spectra, const std::string& title) {
  plot::write_png(tracking_figure(series, spectra, title), path);
}

}  // namespace has
