#include "analysis/band_power.h"

#include <cmath>

#include "analysis/series_check.h"

namespace has::analysis {

std::vector<double> octave_band_edges(const TorqueSpectra& spectra) {
  std::vector<double> edges = {0.0};
  if (spectra.frequency.size() < 2) return {0.0, 1.0};
  const double first_bin = spectra.frequency[1];
  double edge = std::exp2(std::floor(std::log2(first_bin)) + 1.0);
  const double top = spectra.frequency.back();
  for (;;) {
    edges.push_back(edge);
    if (edge > top) return edges;
    edge *= 2.0;
  }
}

std::vector<BandPower> band_powers(const TorqueSpectra& spectra, const std::vector<double>& edges) {
  check_series(edges, "band edges", 2);
  for (std::size_t b = 1; b < edges.size(); ++b) {
    if (!(edges[b] > edges[b - 1]))
      throw AnalysisError("band edges: edge " + std::to_string(b) + " is not above edge " +
                          std::to_string(b - 1));
  }
  std::vector<BandPower> bands(edges.size() - 1);
  for (std::size_t b = 0; b < bands.size(); ++b) bands[b] = {edges[b], edges[b + 1], 0.0, 0.0, {}};
  std::size_t b = 0;
  for (std::size_t k = 0; k < spectra.frequency.size(); ++k) {
    const double f = spectra.frequency[k];
    while (b < bands.size() && f >= bands[b].f_end) ++b;
    if (b == bands.size()) break;
    if (f < bands[b].f_begin) continue;
    bands[b].power_a += spectra.power_a[k];
    bands[b].power_m += spectra.power_m[k];
  }
  double whole = 0.0;
  for (std::size_t k = 0; k < spectra.frequency.size(); ++k)
    whole += spectra.power_a[k] + spectra.power_m[k];
  for (BandPower& band : bands) {
    const double in_band = band.power_a + band.power_m;
    if (in_band > kNegligiblePower * whole) band.motor_share = band.power_m / in_band;
  }
  return bands;
}

}  // namespace has::analysis
