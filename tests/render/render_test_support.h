// Helpers shared by the render tests: the default model and states, pixel colour
// classes, projection through the MJCF camera "side", scratch folders.
#pragma once

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <string>

#include <mujoco/mujoco.h>

#include "model/ankle_model.h"
#include "model/plant_types.h"
#include "render/image.h"

namespace has::test {

struct Plant {
  ModelPtr m = load_ankle_model(default_model_path());
  DataPtr d{mj_makeData(m.get())};

  // theta, omega, P1, P2, i -> the mjData, with mj_forward as a caller would do.
  void set(double theta, double p1 = 0.0, double p2 = 0.0, double current = 0.0) {
    State x;
    x << theta, 0.0, p1, p2, current;
    write_state(m.get(), x, d.get());
    mj_forward(m.get(), d.get());
  }
};

// The link material is rgba 0.15 0.35 0.80: blue well above red and green, whatever
// the shading. The sky (0.93 0.94 0.96 to 0.80 0.83 0.88) is not.
inline bool blue_dominant(const unsigned char* p) {
  return p[2] > 60 && p[2] - p[0] > 60 && p[2] - p[1] > 35;
}

inline double saturation(const unsigned char* p) {
  const int mx = std::max({p[0], p[1], p[2]}), mn = std::min({p[0], p[1], p[2]});
  return mx == 0 ? 0.0 : static_cast<double>(mx - mn) / mx;
}

struct Box {
  double x0 = 1e9, y0 = 1e9, x1 = -1e9, y1 = -1e9;  // pixels, y down
  void add(double x, double y) {
    x0 = std::min(x0, x), x1 = std::max(x1, x), y0 = std::min(y0, y), y1 = std::max(y1, y);
  }
  Box grown(double px) const { return {x0 - px, y0 - px, x1 + px, y1 + px}; }
  bool contains(double x, double y) const { return x >= x0 && x <= x1 && y >= y0 && y <= y1; }
};

// Projects a world point through the fixed camera "side" (pinhole, fovy from the
// model) into an image of the given size; x to the right, y down from the top.
inline void project(const mjModel* m, const mjData* d, const double p[3], int width,
                    int height, double* px, double* py) {
  const int cam = mj_name2id(m, mjOBJ_CAMERA, "side");
  const mjtNum* pos = d->cam_xpos + 3 * cam;
  const mjtNum* mat = d->cam_xmat + 9 * cam;  // columns: right, up, backwards
  double rel[3] = {p[0] - pos[0], p[1] - pos[1], p[2] - pos[2]};
  const double xr = rel[0] * mat[0] + rel[1] * mat[3] + rel[2] * mat[6];
  const double yu = rel[0] * mat[1] + rel[1] * mat[4] + rel[2] * mat[7];
  const double zf = -(rel[0] * mat[2] + rel[1] * mat[5] + rel[2] * mat[8]);
  const double f = 0.5 * height / std::tan(0.5 * m->cam_fovy[cam] * M_PI / 180.0);
  *px = 0.5 * width + f * xr / zf;
  *py = 0.5 * height - f * yu / zf;
}

// The image box of a geom: its bounding box's eight corners projected.
inline Box geom_box(const mjModel* m, const mjData* d, const char* name, int width, int height) {
  const int g = mj_name2id(m, mjOBJ_GEOM, name);
  const mjtNum* size = m->geom_size + 3 * g;
  double half[3] = {size[0], size[1], size[2]};
  switch (m->geom_type[g]) {
    case mjGEOM_CAPSULE: half[1] = size[0]; half[2] = size[1] + size[0]; break;
    case mjGEOM_CYLINDER: half[1] = size[0]; half[2] = size[1]; break;
    default: break;
  }
  Box box;
  for (int c = 0; c < 8; ++c) {
    const double local[3] = {(c & 1 ? 1 : -1) * half[0], (c & 2 ? 1 : -1) * half[1],
                             (c & 4 ? 1 : -1) * half[2]};
    double world[3];
    for (int i = 0; i < 3; ++i) {
      world[i] = d->geom_xpos[3 * g + i];
      for (int j = 0; j < 3; ++j) world[i] += d->geom_xmat[9 * g + 3 * i + j] * local[j];
    }
    double x, y;
    project(m, d, world, width, height, &x, &y);
    box.add(x, y);
  }
  return box;
}

// A fresh, empty folder for one test, under one folder per test process that is
// removed when the process exits.
inline std::filesystem::path scratch_dir(const std::string& name) {
  struct Root {
    std::filesystem::path path = std::filesystem::temp_directory_path() /
                                 ("has-render-test-" + std::to_string(getpid()));
    ~Root() {
      std::error_code ec;
      std::filesystem::remove_all(path, ec);
    }
  };
  static const Root root;
  const auto dir = root.path / name;
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

inline int count_files(const std::filesystem::path& dir) {
  int n = 0;
  for ([[maybe_unused]] const auto& e : std::filesystem::directory_iterator(dir)) ++n;
  return n;
}

}  // namespace has::test
