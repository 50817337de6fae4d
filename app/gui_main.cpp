// hybrid-studio-gui: the commands of `hybrid-studio` that draw, in their own executable
// so that planning processes load no GL or plotting library (app/gui_handoff.h).
// `hybrid-studio record|screenshot|studio|reproduce|merge ...` execs this with the same
// arguments; it can also be run directly.
//   hybrid-studio reproduce --out DIR            the paper's six runs, Table III, Fig. 3, Fig. 4
//   hybrid-studio reproduce --study tracking --out DIR   the sine-tracking study (docs/tracking.md)
//   hybrid-studio record SCENARIO.json --out FILE.mp4      a video of the plan run on the plant
//   hybrid-studio screenshot SCENARIO.json --out FILE.png  a still of the scene
//   hybrid-studio studio [SETTINGS.json] [--script FILE] [--headless]  the interactive studio
//   hybrid-studio figure PLAN_DIR [--out FILE.png]  a plan folder's tracking figure
// Every failure prints one line naming the problem and exits non-zero.
#include <CLI/CLI.hpp>

#include <algorithm>
#include <cstdio>
#include <iostream>

#include "app/figure_command.h"
#include "app/gui_handoff.h"
#include "app/record.h"
#include "app/reproduce.h"
#include "app/studies.h"
#include "app/tracking_study.h"
#include "app/studio/key_bindings.h"
#include "app/studio/studio_main.h"
#include "app/output_files.h"
#include "app/sweep_figures.h"
#include "sweep/merge_table.h"
#include "scenario/scenario_json.h"

namespace {
std::string_view help_of(std::string_view name) {
  for (const has::GuiCommand& c : has::kGuiCommands)
    if (c.name == name) return c.help;
  return {};
}
// `hybrid-studio merge DIR`: the table, the two figures and a summary.
int merge_command(const std::string& dir, std::string colour_axis, std::string heat_axes) {
  const has::sweep::MergedSweep merged = has::sweep::collect_results(dir);
  const auto has_axis = [&](const std::string& a) {
    return std::find(merged.axis_names.begin(), merged.axis_names.end(), a) != merged.axis_names.end();
  };
  // The options first, so that a typo writes nothing.
  if (colour_axis.empty()) colour_axis = merged.axis_names.front();
  if (!has_axis(colour_axis)) throw std::runtime_error("--color: no axis \"" + colour_axis + "\" in this sweep");
  std::string x_axis, y_axis;
  if (!heat_axes.empty()) {
    const auto comma = heat_axes.find(',');
    if (comma == std::string::npos) throw std::runtime_error("--heat " + heat_axes + ": expected X_AXIS,Y_AXIS");
    x_axis = heat_axes.substr(0, comma), y_axis = heat_axes.substr(comma + 1);
    for (const std::string& a : {x_axis, y_axis})
      if (!has_axis(a)) throw std::runtime_error("--heat: no axis \"" + a + "\" in this sweep");
  } else if (merged.axis_names.size() >= 2) {
    x_axis = merged.axis_names[0], y_axis = merged.axis_names[1];
  }
  has::write_file_atomically(dir + "/merged.csv", has::sweep::merged_csv(merged));
  std::printf("wrote %s/merged.csv\n", dir.c_str());
  try {
    has::write_pareto_png(merged, colour_axis, dir + "/pareto.png");
    std::printf("wrote %s/pareto.png\n", dir.c_str());
  } catch (const std::runtime_error& e) {
    std::printf("no Pareto front: %s\n", e.what());
  }
  if (x_axis.empty()) {
    std::printf("no heat map: the sweep has one axis\n");
  } else if (const std::string why = has::write_heat_map_png(merged, x_axis, y_axis, dir + "/heatmap.png"); !why.empty()) {
    std::printf("no heat map over %s and %s: %s\n", x_axis.c_str(), y_axis.c_str(), why.c_str());
  } else {
    std::printf("wrote %s/heatmap.png (cost over %s and %s)\n", dir.c_str(), x_axis.c_str(), y_axis.c_str());
  }
  std::fputs(has::sweep::merge_summary(merged).c_str(), stdout);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Hybrid Actuator Studio: optimal torque sharing of a pneumatic-electric ankle"};
  app.require_subcommand(1);

  std::string reproduce_out;
  CLI::App* reproduce = app.add_subcommand("reproduce", std::string(help_of("reproduce")));
  reproduce->add_option("--out", reproduce_out, "Output folder")->required();
  bool studies = false;
  CLI::Option* studies_flag = reproduce->add_flag(
      "--studies", studies, "Run the studies of assets/sweeps/ (design, robustness) instead of the paper's runs");
  std::string study;
  reproduce
      ->add_option("--study", study,
                   "Run one study instead of the paper's runs: tracking (sines from 0.2 to 5 Hz, the three "
                   "actuator sets; docs/tracking.md)")
      ->check(CLI::IsMember({"tracking"}))
      ->excludes(studies_flag);

  std::string record_scenario, record_out;
  CLI::App* record = app.add_subcommand("record", std::string(help_of("record")));
  record->add_option("scenario", record_scenario, "Scenario JSON file")->required();
  record->add_option("--out", record_out, "Output video (.mp4); the trajectory goes beside it as .csv")->required();

  std::string shot_scenario, shot_out;
  CLI::App* screenshot = app.add_subcommand("screenshot", std::string(help_of("screenshot")));
  screenshot->add_option("scenario", shot_scenario, "Scenario JSON file")->required();
  screenshot->add_option("--out", shot_out, "Output image (.png)")->required();

  has::studio::StudioOptions studio_options;
  std::string studio_size;
  CLI::App* studio = app.add_subcommand("studio", std::string(help_of("studio")));
  studio->add_option("settings", studio_options.settings, "Settings (a scenario JSON file); default: the paper's Case 1");
  studio->add_option("--script", studio_options.script, "Session script to run (see docs/user-guide.md)");
  studio->add_flag("--headless", studio_options.headless, "Draw offscreen through OSMesa, no window (needs --script)");
  studio->add_option("--size", studio_size, "Window or frame size, WIDTHxHEIGHT (default 1280x800)");
  studio->add_option("--samples", studio_options.samples, "Multisampling of the window (default 0)")
      ->check(CLI::Range(0, 16));
  bool print_keys = false;
  studio->add_flag("--print-keys", print_keys, "Print every key and mouse action as a Markdown table, and exit");

  std::string merge_dir, merge_colour, merge_heat;
  CLI::App* merge = app.add_subcommand("merge", std::string(help_of("merge")));
  merge->add_option("folder", merge_dir, "The sweep folder (hybrid-studio sweep --out)")->required();
  merge->add_option("--color", merge_colour, "The axis that colours the Pareto front (default: the first)");
  merge->add_option("--heat", merge_heat, "The two axes of the heat map, X,Y (default: the first two)");

  std::string figure_dir, figure_out;
  CLI::App* figure = app.add_subcommand("figure", std::string(help_of("figure")));
  figure->add_option("folder", figure_dir, "A plan folder (plan --out, a sweep's results/NAME, a reproduce run)")
      ->required();
  figure->add_option("--out", figure_out, "Output image (.png); default: FOLDER/tracking.png");

  CLI11_PARSE(app, argc, argv);
  if (*studio && print_keys) {
    std::fputs(has::studio::bindings_markdown().c_str(), stdout);
    return 0;
  }
  if (*studio) {
    if (!studio_size.empty()) {
      int w = 0, h = 0;
      char tail = 0;
      if (std::sscanf(studio_size.c_str(), "%dx%d%c", &w, &h, &tail) != 2 || w < 320 || h < 240 ||
          w > 1920 || h > 1080) {
        std::fprintf(stderr, "hybrid-studio: error: --size %s: expected WIDTHxHEIGHT within 320x240 and 1920x1080\n",
                     studio_size.c_str());
        return 1;
      }
      studio_options.width = w;
      studio_options.height = h;
    }
    return has::studio::run_studio(studio_options);
  }
  try {
    if (*record) {
      has::record_video(has::load_scenario(record_scenario), record_out, std::cerr);
      std::printf("wrote %s\n", record_out.c_str());
      return 0;
    }
    if (*screenshot) {
      has::take_screenshot(has::load_scenario(shot_scenario), shot_out);
      std::printf("wrote %s\n", shot_out.c_str());
      return 0;
    }
    if (*merge) return merge_command(merge_dir, merge_colour, merge_heat);
    if (*figure) {
      std::printf("wrote %s\n", has::draw_plan_figure(figure_dir, figure_out).c_str());
      return 0;
    }
    if (*reproduce) {
      if (studies) has::run_studies(reproduce_out, std::cout);
      else if (study == "tracking") has::reproduce_tracking_study(has::default_tracking_study(), reproduce_out, std::cout);
      else has::reproduce_paper(reproduce_out, std::cout);
      return 0;
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "hybrid-studio: error: %s\n", e.what());
    return 1;
  }
  return 0;
}
