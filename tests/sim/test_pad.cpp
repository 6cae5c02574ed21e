// The landing pad (issue 24 item 2): a static, drawn, colliding disc in the
// embedded scenes, only when asked for; the carrier rests on it without a crash.
#include <gtest/gtest.h>

#include <mujoco/mujoco.h>

#include "rmpcatch/sim/compiled_scene.hpp"
#include "rmpcatch/sim/world.hpp"

using namespace rmpcatch;
using namespace rmpcatch::sim;

namespace {

WorldParams padWorld(const std::string& scene) {
  WorldParams p;
  p.scene = scene;
  if (scene == "mountain") p.terrain.type = "hill";
  p.pad.enabled = true;
  p.pad.position = Vec3(-20, 5, 0);
  p.pad.radius_m = 0.8;
  p.pad.height_m = 0.2;
  return p;
}

}  // namespace

TEST(Pad, AbsentByDefaultAndADrawnCollidingDiscWhenAsked) {
  const World plain{WorldParams{}};
  EXPECT_LT(mj_name2id(plain.renderModel(), mjOBJ_GEOM, "pad"), 0);
  EXPECT_EQ(sceneKey(WorldParams{}).find("pad="), std::string::npos);
  for (const std::string scene : {"flat", "mountain"}) {
    const WorldParams p = padWorld(scene);
    const World w(p);
    for (const mjModel* m : {w.model(), w.renderModel()}) {
      const int g = mj_name2id(m, mjOBJ_GEOM, "pad");
      ASSERT_GE(g, 0) << scene;
      EXPECT_EQ(m->geom_type[g], mjGEOM_CYLINDER);
      EXPECT_NEAR(m->geom_size[3 * g], 0.8, 1e-12);
      EXPECT_NEAR(m->geom_size[3 * g + 1], 0.1, 1e-12);
      EXPECT_NE(m->geom_conaffinity[g], 0);  // the carrier touches it
      EXPECT_EQ(m->geom_group[g], 0);        // drawn with the terrain
      EXPECT_NE(m->geom_bodyid[g], 0);       // not the world body: touching it is no crash
    }
    EXPECT_NE(sceneKey(p).find("pad="), std::string::npos);
  }
}

TEST(Pad, TheCarrierRestsOnItWithItsMotorsOffWithoutTouchingTheGround) {
  const WorldParams p = padWorld("flat");
  World w(p);
  EXPECT_NEAR(w.carrierRestHeight(), 0.16, 1e-12);  // collision_skids: centre 0.08 below, half height 0.08
  const Vec3 rest(-20, 5, p.pad.topZ() + w.carrierRestHeight());
  w.reset(rest, 0.3, Vec3(0, 0, 20));
  for (int i = 0; i < 1000; ++i) w.step();  // 2 s, rotors at 0
  EXPECT_TRUE(w.carrierTouchesPad());
  EXPECT_FALSE(w.carrierTouchesTerrain());
  EXPECT_NEAR(w.carrierState().p_world.z(), rest.z(), 0.01);
  EXPECT_LT(w.carrierState().v_world.norm(), 1e-3);
  // Beside the pad, on the ground: a crash, not the pad.
  w.reset(Vec3(-15, 5, w.carrierRestHeight()), 0.0, Vec3(0, 0, 20));
  for (int i = 0; i < 100; ++i) w.step();
  EXPECT_FALSE(w.carrierTouchesPad());
  EXPECT_TRUE(w.carrierTouchesTerrain());
}
