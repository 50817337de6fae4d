// The abstract scene (no OpenGL): how the state is drawn into MuJoCo's geoms.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "model/reference_dynamics.h"
#include "render/ankle_scene.h"
#include "render_test_support.h"

namespace has {
namespace {

using test::Plant;

const mjvGeom* find_geom(const mjvScene* scn, int objtype, int objid) {
  for (int i = 0; i < scn->ngeom; ++i)
    if (scn->geoms[i].objtype == objtype && scn->geoms[i].objid == objid) return scn->geoms + i;
  return nullptr;
}

std::vector<const mjvGeom*> find_all(const mjvScene* scn, int objtype, int objid) {
  std::vector<const mjvGeom*> out;
  for (int i = 0; i < scn->ngeom; ++i)
    if (scn->geoms[i].objtype == objtype && scn->geoms[i].objid == objid) out.push_back(scn->geoms + i);
  return out;
}

bool same_rgba(const float* a, const Rgba& b) {
  for (int i = 0; i < 4; ++i)
    if (std::abs(a[i] - b[i]) > 1e-6f) return false;
  return true;
}

std::vector<const mjvGeom*> ghosts(const mjvScene* scn) {
  std::vector<const mjvGeom*> out;
  for (int i = 0; i < scn->ngeom; ++i)
    if (scn->geoms[i].objtype == mjOBJ_UNKNOWN && same_rgba(scn->geoms[i].rgba, ghost_rgba()))
      out.push_back(scn->geoms + i);
  return out;
}

int id(const Plant& p, mjtObj type, const char* name) { return mj_name2id(p.m.get(), type, name); }

TEST(AnkleScene, ColourCodeRunsFromPaleToSaturated) {
  const Rgba pale = muscle_rgba(0.0), full = muscle_rgba(1.0);
  auto sat = [](const Rgba& c) {
    const float mx = std::max({c[0], c[1], c[2]}), mn = std::min({c[0], c[1], c[2]});
    return (mx - mn) / mx;
  };
  EXPECT_LT(sat(pale), 0.25f);
  EXPECT_GT(sat(full), 0.9f);
  EXPECT_GT(full[0], full[1]);  // orange-red: red above green above blue
  EXPECT_GT(full[1], full[2]);
  EXPECT_EQ(muscle_rgba(-3.0), pale);  // clamped
  EXPECT_EQ(muscle_rgba(7.0), full);
  EXPECT_LT(sat(slack_muscle_rgba()), 0.05f);
  EXPECT_GT(motor_rgba(1.0)[1], motor_rgba(0.0)[1]);
}

TEST(AnkleScene, MuscleColourAndThicknessFollowPressure) {
  Plant p;
  AnkleScene scene(p.m.get());
  const int m1 = id(p, mjOBJ_GEOM, "muscle1"), m2 = id(p, mjOBJ_GEOM, "muscle2");
  p.set(0.0, 0.0, 0.5);
  scene.update(p.d.get());
  const mjvGeom low = *find_geom(scene.scene(), mjOBJ_GEOM, m1);
  EXPECT_TRUE(same_rgba(low.rgba, muscle_rgba(0.0)));
  EXPECT_TRUE(same_rgba(find_geom(scene.scene(), mjOBJ_GEOM, m2)->rgba, muscle_rgba(0.5)));
  p.set(0.0, 1.0, 0.5);
  scene.update(p.d.get());
  const mjvGeom high = *find_geom(scene.scene(), mjOBJ_GEOM, m1);
  EXPECT_TRUE(same_rgba(high.rgba, muscle_rgba(1.0)));
  EXPECT_GT(high.size[0], 1.3f * low.size[0]);
  EXPECT_FLOAT_EQ(low.size[0], static_cast<float>(p.m->geom_size[3 * m1]));
  // The model itself is untouched.
  EXPECT_FLOAT_EQ(p.m->geom_rgba[4 * m1 + 0], 0.5f);
}

TEST(AnkleScene, SlackStringIsDashedAndPaleAndItsMuscleGrey) {
  Plant p;
  AnkleScene scene(p.m.get());
  const int s1 = id(p, mjOBJ_TENDON, "string1"), s2 = id(p, mjOBJ_TENDON, "string2");
  // theta = 0.35 needs L0 eps1 = 0.25 P1 >= r theta = 0.175 for string 1 to be taut.
  p.set(0.35, 0.05, 0.3);
  const JointTorques t = joint_torques(read_plant_parameters(p.m.get()), read_state(p.m.get(), p.d.get()));
  ASSERT_EQ(t.h1, 0.0);
  ASSERT_EQ(t.h2, 1.0);
  scene.update(p.d.get());
  const mjvScene* scn = scene.scene();
  EXPECT_TRUE(same_rgba(find_geom(scn, mjOBJ_GEOM, id(p, mjOBJ_GEOM, "muscle1"))->rgba,
                        slack_muscle_rgba()));
  EXPECT_TRUE(same_rgba(find_geom(scn, mjOBJ_GEOM, id(p, mjOBJ_GEOM, "muscle2"))->rgba,
                        muscle_rgba(0.3)));
  const auto slack = find_all(scn, mjOBJ_TENDON, s1), taut = find_all(scn, mjOBJ_TENDON, s2);
  ASSERT_FALSE(slack.empty());
  ASSERT_FALSE(taut.empty());
  for (const mjvGeom* g : slack) EXPECT_TRUE(same_rgba(g->rgba, slack_string_rgba()));
  for (const mjvGeom* g : taut) EXPECT_TRUE(same_rgba(g->rgba, taut_string_rgba()));
  // Dashes: many short pieces with gaps; the taut string is one continuous line.
  double slack_drawn = 0, taut_drawn = 0;
  for (const mjvGeom* g : slack) slack_drawn += 2 * g->size[2];
  for (const mjvGeom* g : taut) taut_drawn += 2 * g->size[2];
  EXPECT_GT(slack.size(), 8u);
  for (const mjvGeom* g : slack) EXPECT_LE(2 * g->size[2], 0.05f + 1e-5f);
  // The drawn paths: 0.4 straight down from the muscle to the pulley's side, then round
  // the rim (radius 0.5 plus the string's) to the anchor, 45 degrees -+ theta away.
  // (MuJoCo's ten_length is longer: its wrap goes over the top of the pulley.)
  const double slack_len = 0.4 + (M_PI / 4 - 0.35) * (0.5 + 0.009);
  const double taut_len = 0.4 + (M_PI / 4 + 0.35) * (0.5 + 0.012);
  EXPECT_LT(slack_drawn, 0.75 * slack_len);
  EXPECT_GT(slack_drawn, 0.45 * slack_len);
  EXPECT_NEAR(taut_drawn, taut_len, 0.01 * taut_len);
}

TEST(AnkleScene, StringsRunDownTheMuscleSideAndRoundThePulleyRim) {
  Plant p;
  AnkleScene scene(p.m.get());
  const int pulley = id(p, mjOBJ_GEOM, "pulley");
  for (double theta : {0.0, -0.55, 0.35}) {
    p.set(theta, 0.6, 0.6);
    scene.update(p.d.get());
    const double radius = p.m->geom_size[3 * pulley];
    for (int k = 0; k < 2; ++k) {
      const double side = k == 0 ? 1.0 : -1.0;
      const auto segs = find_all(scene.scene(), mjOBJ_TENDON,
                                 id(p, mjOBJ_TENDON, k == 0 ? "string1" : "string2"));
      ASSERT_FALSE(segs.empty());
      for (const mjvGeom* g : segs) {
        // Never through the pulley (MuJoCo draws a chord), never over its top.
        EXPECT_GE(std::hypot(g->pos[0], g->pos[2]), 0.99 * radius) << "theta " << theta;
        if (g->pos[2] > 0.05) {
          EXPECT_NEAR(g->pos[0], side * radius, 0.03) << "theta " << theta;
        }
      }
    }
  }
}

TEST(AnkleScene, MotorHousingAndArcShowTheMotorTorque) {
  Plant p;
  AnkleScene scene(p.m.get());
  const int housing = id(p, mjOBJ_GEOM, "motor_housing");
  auto arrow = [&]() -> const mjvGeom* {
    for (int i = 0; i < scene.scene()->ngeom; ++i)
      if (scene.scene()->geoms[i].type == mjGEOM_ARROW) return scene.scene()->geoms + i;
    return nullptr;
  };
  p.set(0.0, 0.2, 0.2, 0.0);
  scene.update(p.d.get());
  EXPECT_TRUE(same_rgba(find_geom(scene.scene(), mjOBJ_GEOM, housing)->rgba, motor_rgba(0.0)));
  EXPECT_EQ(arrow(), nullptr);

  // i = 0.5: tau_m = ki i = 1.0 of at most ki (1 + vc) / Rm = 2.02.
  p.set(0.0, 0.2, 0.2, 0.5);
  scene.update(p.d.get());
  EXPECT_TRUE(same_rgba(find_geom(scene.scene(), mjOBJ_GEOM, housing)->rgba, motor_rgba(1.0 / 2.02)));
  ASSERT_NE(arrow(), nullptr);
  // Positive torque turns theta up, counter-clockwise for this camera: from the top of
  // the arc towards -x.
  EXPECT_LT(arrow()->pos[0], 0.0f);
  p.set(0.0, 0.2, 0.2, -0.5);
  scene.update(p.d.get());
  ASSERT_NE(arrow(), nullptr);
  EXPECT_GT(arrow()->pos[0], 0.0f);
}

TEST(AnkleScene, GhostsAreTheLinkAtTheirAngles) {
  Plant p;
  AnkleScene at_rest(p.m.get()), turned(p.m.get());
  p.set(0.0);
  at_rest.update(p.d.get(), {0.8});
  p.set(0.8);
  turned.update(p.d.get());
  const auto g = ghosts(at_rest.scene());
  ASSERT_EQ(g.size(), 2u);  // link and foot
  for (const char* name : {"link", "foot"}) {
    const mjvGeom* real = find_geom(turned.scene(), mjOBJ_GEOM, id(p, mjOBJ_GEOM, name));
    bool matched = false;
    for (const mjvGeom* ghost : g) {
      if (ghost->type != real->type) continue;
      matched = true;
      for (int i = 0; i < 3; ++i) EXPECT_NEAR(ghost->pos[i], real->pos[i], 1e-5) << name;
      for (int i = 0; i < 9; ++i) EXPECT_NEAR(ghost->mat[i], real->mat[i], 1e-5) << name;
    }
    EXPECT_TRUE(matched) << name;
  }
  EXPECT_LT(ghost_rgba()[3], 0.5f);
}

TEST(AnkleScene, LongGhostListsAreThinnedKeepingTheEnd) {
  Plant p;
  p.set(-1.0);
  AnkleScene scene(p.m.get());
  std::vector<double> plan;
  for (int k = 1; k <= 150; ++k) plan.push_back(-1.0 + k / 150.0 * 1.0);  // ends at 0
  scene.update(p.d.get(), plan);
  const auto g = ghosts(scene.scene());
  EXPECT_EQ(g.size(), 2u * AnkleScene::kMaxGhosts);
  // The last ghost foot hangs straight down (theta = 0): centred under the axis.
  bool found_end = false;
  const int foot = id(p, mjOBJ_GEOM, "foot");
  for (const mjvGeom* ghost : g)
    if (ghost->type == mjGEOM_BOX && std::abs(ghost->pos[0] - p.m->geom_pos[3 * foot]) < 1e-5 &&
        std::abs(ghost->pos[2] - p.m->geom_pos[3 * foot + 2]) < 1e-5)
      found_end = true;
  EXPECT_TRUE(found_end);
  EXPECT_LT(scene.scene()->ngeom, scene.scene()->maxgeom);
}

TEST(AnkleScene, TargetMarkerTurnsToTheTargetAngle) {
  Plant p;
  p.set(0.0);
  AnkleScene scene(p.m.get());
  const int target = id(p, mjOBJ_GEOM, "target");
  scene.update(p.d.get());
  const mjvGeom home = *find_geom(scene.scene(), mjOBJ_GEOM, target);
  EXPECT_NEAR(home.pos[0], 0.0, 1e-6);
  scene.update(p.d.get(), {}, 0.5);
  const mjvGeom turned = *find_geom(scene.scene(), mjOBJ_GEOM, target);
  const double r = std::hypot(home.pos[0], home.pos[2]);
  EXPECT_NEAR(turned.pos[0], r * std::sin(0.5), 1e-5);  // +theta swings to +x
  EXPECT_NEAR(turned.pos[2], -r * std::cos(0.5), 1e-5);
}

TEST(AnkleScene, PositionsComeFromQposEvenWithoutForward) {
  Plant p;
  AnkleScene scene(p.m.get());
  p.set(0.0);
  State x;
  x << 0.6, 0.0, 0.0, 0.0, 0.0;
  write_state(p.m.get(), x, p.d.get());  // no mj_forward: xpos is still theta = 0
  scene.update(p.d.get());
  EXPECT_DOUBLE_EQ(scene.theta(), 0.6);
  const mjvGeom* link = find_geom(scene.scene(), mjOBJ_GEOM, id(p, mjOBJ_GEOM, "link"));
  EXPECT_GT(link->pos[0], 0.1f);
}

TEST(AnkleScene, ModelWithoutTheSideCameraIsRefused) {
  const auto dir = test::scratch_dir("nocamera");
  const std::string path = (dir / "bare.xml").string();
  std::ofstream(path) << "<mujoco><worldbody><geom type='sphere' size='0.1'/></worldbody></mujoco>";
  char error[500] = "";
  mjModel* m = mj_loadXML(path.c_str(), nullptr, error, sizeof error);
  ASSERT_NE(m, nullptr) << error;
  try {
    AnkleScene scene(m);
    ADD_FAILURE() << "no error";
  } catch (const RenderError& e) {
    EXPECT_NE(std::string(e.what()).find("\"side\""), std::string::npos) << e.what();
  }
  mj_deleteModel(m);
}

}  // namespace
}  // namespace has
