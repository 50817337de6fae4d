#include "app/figure_command.h"

#include "app/plan_files.h"
#include "app/plan_folder.h"
#include "app/tracking_figure.h"

namespace has {

std::string draw_plan_figure(const std::string& folder, const std::string& out) {
  const PlanFolder plan = read_plan_folder(folder);
  const std::string path = out.empty() ? folder + "/" + std::string(kPlanFigureName) : out;
  write_tracking_figure(path, plan.series, plan.spectra, plan.title);
  return path;
}

}  // namespace has
