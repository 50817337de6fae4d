#include "app/trajectory_csv.h"

#include <stdexcept>

#include "app/output_files.h"

namespace has {
namespace {

void append(std::string* csv, double value) {
  if (!csv->empty() && csv->back() != '\n') *csv += ',';
  *csv += format_double(value);
}

void append_empty(std::string* csv) { *csv += ','; }

}  // namespace

std::string trajectory_csv(const std::vector<TrajectoryRow>& rows, bool disturbance_column,
                           const ReferenceColumns* reference) {
  if (reference && (reference->theta.size() != rows.size() || reference->omega.size() != rows.size()))
    throw std::invalid_argument("trajectory_csv: the reference columns are not as long as the rows");
  std::string csv = "t,theta,omega,P1,P2,i,vv1,vv2,vm,tau_a,tau_m,h1,h2";
  if (disturbance_column) csv += ",disturbance";
  if (reference) csv += ",theta_ref,omega_ref";
  csv += '\n';
  for (std::size_t r = 0; r < rows.size(); ++r) {
    const TrajectoryRow& row = rows[r];
    csv += format_double(row.t);
    for (int k = 0; k < kStateDim; ++k) append(&csv, row.x[k]);
    for (int k = 0; k < kControlDim; ++k) row.u ? append(&csv, (*row.u)[k]) : append_empty(&csv);
    for (double v : {row.torques.tau_a, row.torques.tau_m, row.torques.h1, row.torques.h2}) append(&csv, v);
    if (disturbance_column) append(&csv, row.disturbance.value_or(0.0));
    if (reference) {
      append(&csv, reference->theta[r]);
      append(&csv, reference->omega[r]);
    }
    csv += '\n';
  }
  return csv;
}

}  // namespace has
