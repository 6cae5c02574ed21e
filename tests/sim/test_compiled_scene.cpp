#include <gtest/gtest.h>

#include <unistd.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <regex>
#include <set>
#include <string>

#include "rmpcatch/common/resources.hpp"
#include "rmpcatch/sim/compiled_scene.hpp"
#include "rmpcatch/sim/world.hpp"

using namespace rmpcatch;
using namespace rmpcatch::sim;

namespace {

WorldParams sceneParams(const std::string& scene) {
  WorldParams p;
  p.scene = scene;
  if (scene == "mountain") p.terrain.type = "hill";
  return p;
}

WorldParams singleModel(WorldParams p) {
  p.separate_render_model = false;
  return p;
}

// Names of the geoms of class "visual" or "target" in the embedded models.
std::set<std::string> visualClassGeoms() {
  std::set<std::string> names;
  const std::regex geom("<geom\\b[^>]*>");
  const std::regex name("\\bname=\"([^\"]+)\"");
  const std::regex cls("\\bclass=\"(visual|target)\"");
  for (const auto& file : resourceNames("models/")) {
    const std::string text(*resource(file));
    for (auto it = std::sregex_iterator(text.begin(), text.end(), geom); it != std::sregex_iterator(); ++it) {
      const std::string tag = it->str();
      std::smatch n;
      if (std::regex_search(tag, cls) && std::regex_search(tag, n, name)) names.insert(n[1]);
    }
  }
  return names;
}

std::set<std::string> geomNames(const mjModel* m) {
  std::set<std::string> names;
  for (int g = 0; g < m->ngeom; ++g) names.insert(mj_id2name(m, mjOBJ_GEOM, g));
  return names;
}

// Bitwise comparison of n values; on a difference, says where.
template <class T>
::testing::AssertionResult sameBits(const char* what, const T* a, const T* b, int n) {
  for (int i = 0; i < n; ++i) {
    if (std::memcmp(a + i, b + i, sizeof(T)) != 0) {
      return ::testing::AssertionFailure() << what << "[" << i << "]: " << a[i] << " vs " << b[i];
    }
  }
  return ::testing::AssertionSuccess();
}

::testing::AssertionResult samePhysicsState(const World& a, const World& b) {
  const mjModel* m = a.model();
  const mjData* da = a.data();
  const mjData* db = b.data();
  if (da->time != db->time) return ::testing::AssertionFailure() << "time " << da->time << " vs " << db->time;
  if (da->ncon != db->ncon) return ::testing::AssertionFailure() << "ncon " << da->ncon << " vs " << db->ncon;
  if (da->nefc != db->nefc) return ::testing::AssertionFailure() << "nefc " << da->nefc << " vs " << db->nefc;
  for (auto r : {sameBits("qpos", da->qpos, db->qpos, m->nq), sameBits("qvel", da->qvel, db->qvel, m->nv),
                 sameBits("qacc", da->qacc, db->qacc, m->nv), sameBits("ctrl", da->ctrl, db->ctrl, m->nu),
                 sameBits("qacc_warmstart", da->qacc_warmstart, db->qacc_warmstart, m->nv),
                 sameBits("xpos", da->xpos, db->xpos, 3 * m->nbody),
                 sameBits("efc_force", da->efc_force, db->efc_force, da->nefc)}) {
    if (!r) return r;
  }
  return ::testing::AssertionSuccess();
}

// Both worlds from the same start under the same rotor commands for `steps`
// steps, then samePhysicsState.
::testing::AssertionResult flyAlike(World& a, World& b, int steps) {
  const RotorArray cmd{2.4, 2.6, 2.5, 2.45, 2.55, 2.5};
  for (World* w : {&a, &b}) w->reset(Vec3(0, 0, 10), 0.2, Vec3(0, 0, 15));
  for (int i = 0; i < steps; ++i) {
    for (World* w : {&a, &b}) {
      w->setRotorCommands(cmd);
      w->step();
    }
  }
  return samePhysicsState(a, b);
}

// Flies both worlds with the same rotor commands and compares their physics
// after every step; returns the number of steps with contacts.
int flyBothAndCompare(World& split, World& single, const Vec3& start, double yaw, int steps,
                      double (*thrust_n)(int step, int rotor)) {
  split.reset(start, yaw, Vec3(1, 2, 18));
  single.reset(start, yaw, Vec3(1, 2, 18));
  int contact_steps = 0;
  for (int i = 0; i < steps; ++i) {
    RotorArray cmd;
    for (int k = 0; k < kNumRotors; ++k) cmd[static_cast<std::size_t>(k)] = thrust_n(i, k);
    split.setRotorCommands(cmd);
    single.setRotorCommands(cmd);
    split.setTargetPosition(Vec3(1 + 0.001 * i, 2, 18));
    single.setTargetPosition(Vec3(1 + 0.001 * i, 2, 18));
    split.step();
    single.step();
    EXPECT_TRUE(samePhysicsState(split, single)) << "after step " << i;
    if (::testing::Test::HasFailure()) break;
    contact_steps += split.data()->ncon > 0;
  }
  EXPECT_EQ(split.carrierTouchesTerrain(), single.carrierTouchesTerrain());
  EXPECT_EQ(split.groundClearance(), single.groundClearance());
  return contact_steps;
}

std::filesystem::path tempDir(const std::string& name) {
  auto d = std::filesystem::temp_directory_path() / ("rmpcatch_test_" + name + "_" + std::to_string(getpid()));
  std::filesystem::create_directories(d);
  return d;
}

// The embedded models written out as files, `edit` applied to each text.
std::filesystem::path writeModels(const std::filesystem::path& dir, std::string (*edit)(std::string) = nullptr) {
  for (const auto& file : resourceNames("models/")) {
    std::string text(*resource(file));
    if (edit) text = edit(text);
    std::ofstream(dir / file.substr(std::strlen("models/"))) << text;
  }
  return dir / "scene_flat.xml";
}

}  // namespace

TEST(CompiledScene, PhysicsModelLeavesOutExactlyTheVisualAndTargetClassGeoms) {
  for (const char* scene : {"flat", "mountain"}) {
    const CompiledScene s(sceneParams(scene));
    ASSERT_TRUE(s.split()) << scene;
    const std::set<std::string> full = geomNames(s.renderModel());
    const std::set<std::string> physics = geomNames(s.physicsModel());
    std::set<std::string> stripped;
    for (const auto& n : full) {
      if (!physics.count(n)) stripped.insert(n);
    }
    EXPECT_EQ(stripped, visualClassGeoms()) << scene;
    EXPECT_EQ(s.strippedGeoms(), 53) << scene;  // 46 carrier + 7 target
    for (int g = 0; g < s.physicsModel()->ngeom; ++g) {
      const mjModel* m = s.physicsModel();
      EXPECT_TRUE(m->geom_contype[g] != 0 || m->geom_conaffinity[g] != 0) << mj_id2name(m, mjOBJ_GEOM, g);
    }
  }
}

TEST(CompiledScene, PhysicsAndRenderModelShareBodiesJointsMocapAndCameras) {
  for (const char* scene : {"flat", "mountain"}) {
    const CompiledScene s(sceneParams(scene));
    const mjModel* p = s.physicsModel();
    const mjModel* r = s.renderModel();
    EXPECT_EQ(p->nq, r->nq);
    EXPECT_EQ(p->nv, r->nv);
    EXPECT_EQ(p->nu, r->nu);
    EXPECT_EQ(p->nmocap, r->nmocap);
    ASSERT_EQ(p->nbody, r->nbody);
    ASSERT_EQ(p->ncam, r->ncam);
    for (int b = 0; b < p->nbody; ++b) {
      EXPECT_STREQ(mj_id2name(p, mjOBJ_BODY, b), mj_id2name(r, mjOBJ_BODY, b));
      EXPECT_EQ(p->body_mass[b], r->body_mass[b]) << b;
      for (int k = 0; k < 3; ++k) EXPECT_EQ(p->body_inertia[3 * b + k], r->body_inertia[3 * b + k]) << b;
    }
    for (int c = 0; c < p->ncam; ++c) {
      EXPECT_STREQ(mj_id2name(p, mjOBJ_CAMERA, c), mj_id2name(r, mjOBJ_CAMERA, c));
      EXPECT_EQ(p->cam_fovy[c], r->cam_fovy[c]);
    }
    EXPECT_EQ(p->opt.timestep, r->opt.timestep);
    EXPECT_EQ(p->ntex, 0) << scene;  // the physics model draws nothing (mjcf_text.hpp removeTextures)
    EXPECT_GE(r->ntex, 2) << scene;  // the sky box and the ground's checkers
    EXPECT_EQ(p->nmat, r->nmat) << scene;
    EXPECT_EQ(p->nhfield, r->nhfield);
    if (p->nhfield > 0) {
      EXPECT_EQ(0, std::memcmp(p->hfield_data, r->hfield_data, sizeof(float) * p->nhfielddata));
    }
  }
}

// The only contacts the physics model can make, listed so that no step runs the
// broad phase: carrier collision geoms against the ground (and the height field).
TEST(CompiledScene, PhysicsModelListsTheCarrierVsTerrainContactPairs) {
  const CompiledScene flat(sceneParams("flat"));
  const CompiledScene mountain(sceneParams("mountain"));
  EXPECT_EQ(flat.listedContactPairs(), 2);
  EXPECT_EQ(mountain.listedContactPairs(), 4);
  const mjModel* m = mountain.physicsModel();
  for (int p = 0; p < m->npair; ++p) {
    EXPECT_EQ(m->geom_bodyid[m->pair_geom1[p]], 0);
    EXPECT_EQ(m->geom_bodyid[m->pair_geom2[p]], mountain.ids().carrier_body);
  }
  EXPECT_EQ(CompiledScene(singleModel(sceneParams("flat"))).listedContactPairs(), 0);
}

// The split must not change the physics: the same commands give bit-identical
// states to a World on the single full model (as before the split), in the air
// and in ground / height-field contact.
TEST(CompiledScene, PhysicsStateEqualsTheSingleFullModelBitForBit) {
  {
    World split(sceneParams("flat"));
    World single(singleModel(sceneParams("flat")));
    ASSERT_FALSE(single.scene().split());
    ASSERT_EQ(single.model()->ngeom, split.model()->ngeom + 53);
    ASSERT_GT(split.scene().listedContactPairs(), 0);  // against dynamic collision of the full model
    // Tilting climb-out, then motors off: a fall onto the ground plane.
    const int contact_steps = flyBothAndCompare(split, single, Vec3(0, 0, 1.0), 0.3, 3000, [](int i, int k) {
      if (i > 600) return 0.0;
      return 2.6 + 0.3 * std::sin(0.01 * i + k) + (k < 3 ? 0.2 : -0.2);
    });
    EXPECT_GT(contact_steps, 100);
  }
  {
    World split(sceneParams("mountain"));
    World single(singleModel(sceneParams("mountain")));
    // Dropped onto the flank of the hill (centre (20, 0), 8 m high).
    const int contact_steps =
        flyBothAndCompare(split, single, Vec3(16, 2, 9.5), -0.7, 2000, [](int i, int) { return i < 200 ? 2.0 : 0.5; });
    EXPECT_GT(contact_steps, 100);
  }
}

TEST(SceneCache, EqualParamsShareOneCompiledSceneOtherTerrainGetsAnother) {
  SceneCache cache;
  WorldParams a = sceneParams("mountain");
  WorldParams b = a;
  b.motor.tau_up_s = 0.02;  // the motor lag is not part of the compiled model
  WorldParams c = a;
  c.terrain.peak_height_m = 6.0;
  const auto sa = cache.get(a);
  const auto sb = cache.get(b);
  const auto sc = cache.get(c);
  EXPECT_EQ(sa.get(), sb.get());
  EXPECT_EQ(sa->physicsModel(), sb->physicsModel());
  EXPECT_NE(sa.get(), sc.get());
  EXPECT_NE(sa->physicsModel(), sc->physicsModel());
  EXPECT_EQ(cache.compilations(), 2u);
  EXPECT_EQ(cache.size(), 2u);

  World wa(a, cache);
  World wb(b, cache);
  EXPECT_EQ(wa.model(), wb.model());
  EXPECT_NE(wa.data(), wb.data());
  EXPECT_EQ(wb.params().motor.tau_up_s, 0.02);
  EXPECT_EQ(cache.compilations(), 2u);
  EXPECT_NEAR(World(c, cache).terrainHeight(20, 0), 6.0, 1e-9);
}

TEST(SceneCache, KeepsTheScenesUsedLastAndDroppedOnesLiveOnInTheirWorlds) {
  SceneCache cache(2);
  WorldParams p = sceneParams("mountain");
  auto first = std::make_unique<World>(p, cache);
  for (double h : {5.0, 6.0, 7.0}) {
    WorldParams q = p;
    q.terrain.peak_height_m = h;
    cache.get(q);
  }
  EXPECT_EQ(cache.size(), 2u);
  first->step();  // its scene left the cache but not the World
  EXPECT_NEAR(first->terrainHeight(20, 0), 8.0, 1e-9);
  World again(p, cache);  // compiled anew
  EXPECT_EQ(cache.compilations(), 5u);
}

TEST(SceneCache, AdoptedScenesAreSharedNotCompiledAgainAndComeFirst) {
  SceneCache checked;
  WorldParams a = sceneParams("mountain");
  WorldParams b = a;
  b.terrain.peak_height_m = 6.0;
  const auto sa = checked.get(a);
  checked.get(b);  // b used last
  SceneCache worker(2);
  WorldParams own = a;
  own.terrain.peak_height_m = 7.0;
  worker.get(own);
  worker.adopt(checked);
  EXPECT_EQ(worker.compilations(), 1u);  // only its own
  EXPECT_EQ(worker.size(), 2u);          // the capacity holds: b, a (its own one dropped, used before)
  EXPECT_EQ(worker.get(a).get(), sa.get());
  EXPECT_EQ(worker.compilations(), 1u);
  EXPECT_EQ(checked.compilations(), 2u);  // the source is unchanged
  EXPECT_EQ(checked.size(), 2u);
  worker.get(own);  // dropped: compiled anew
  EXPECT_EQ(worker.compilations(), 2u);
}

TEST(SceneCache, AWorldFromTheCacheFliesLikeOneThatCompiledItsOwn) {
  SceneCache cache;
  const WorldParams p = sceneParams("flat");
  World cached(p, cache);
  forgetCompiledMjcf();  // its own compilation, not copies of the cached scene's text
  World own(p);
  EXPECT_TRUE(flyAlike(cached, own, 500));
}

TEST(World, ASceneCompiledForOtherParamsIsRejected) {
  auto scene = std::make_shared<const CompiledScene>(sceneParams("flat"));
  WorldParams other = sceneParams("flat");
  other.timestep_s = 0.001;
  EXPECT_THROW({ World w(other, scene); }, ModelError);
  EXPECT_NO_THROW({ World w(sceneParams("flat"), scene); });
}

TEST(CompiledScene, UserSceneFileWithIncludesSplitsLikeTheEmbeddedOne) {
  const auto dir = tempDir("user_scene");
  WorldParams p;
  p.model_file = writeModels(dir).string();
  const CompiledScene s(p);
  EXPECT_TRUE(s.split()) << s.whyNotSplit();
  EXPECT_EQ(s.strippedGeoms(), 53);
  EXPECT_EQ(s.listedContactPairs(), 2);
  std::filesystem::remove_all(dir);
}

TEST(CompiledScene, UserSceneWhoseMassComesFromVisualGeomsKeepsOneModel) {
  const auto dir = tempDir("user_scene_mass");
  WorldParams p;
  p.model_file = writeModels(dir, [](std::string t) {
                   t = std::regex_replace(t, std::regex(" inertiafromgeom=\"false\""), "");
                   t = std::regex_replace(t, std::regex("<inertial [^>]*/>"), "");
                   return std::regex_replace(t, std::regex("(class=\"(visual|target)\">\\s*<geom [^>]*) density=\"0\""), "$1");
                 }).string();
  const CompiledScene s(p);
  EXPECT_FALSE(s.split());
  EXPECT_FALSE(s.whyNotSplit().empty());
  EXPECT_GT(s.vehicle().mass_kg, 0.0);
  std::printf("why not split: %s\n", s.whyNotSplit().c_str());
  World w(p);  // flies on the one model
  w.step();
  EXPECT_EQ(w.model(), w.renderModel());
  std::filesystem::remove_all(dir);
}

TEST(CompiledScene, UserSceneWithItsOwnContactPairsKeepsDynamicCollision) {
  const auto dir = tempDir("user_scene_pairs");
  WorldParams p;
  p.model_file = writeModels(dir, [](std::string t) {
                   const std::string pair = "<contact><pair geom1=\"ground\" geom2=\"collision_disc\"/></contact>\n</mujoco>";
                   return t.find("rmpcatch_flat") == std::string::npos ? t : std::regex_replace(t, std::regex("</mujoco>"), pair);
                 }).string();
  const CompiledScene s(p);
  EXPECT_TRUE(s.split());
  EXPECT_EQ(s.listedContactPairs(), 0);
  EXPECT_EQ(s.physicsModel()->npair, 1);
  EXPECT_EQ(s.physicsModel()->opt.collision, mjCOL_ALL);
  std::filesystem::remove_all(dir);
}

TEST(CompiledScene, TouchableTargetKeepsListedContactPairs) {
  sim::WorldParams plain, net;
  net.target_collision = true;
  const sim::CompiledScene a(plain), b(net);
  EXPECT_NE(sim::sceneKey(plain), sim::sceneKey(net));
  EXPECT_GT(a.listedContactPairs(), 0);
  // The carrier's collision geoms against the target's disc come on top.
  EXPECT_GT(b.listedContactPairs(), a.listedContactPairs());
  EXPECT_EQ(b.physicsModel()->ngeom, a.physicsModel()->ngeom + 1);
  EXPECT_EQ(b.net().radius_m, a.net().radius_m);
}

// A scene whose MJCF text equals one compiled before in this process starts
// from copies of those models: scenes whose keys differ only in what is set
// after compiling (timestep, camera fovy, off-screen size) compile the text
// once, and fly exactly as a scene compiled from scratch.
TEST(SceneCache, AnEqualMjcfTextIsCompiledOncePerProcess) {
  WorldParams a = sceneParams("mountain");
  a.terrain.peak_height_m = 6.125;  // a text no other test of this process compiles
  WorldParams b = a;
  b.camera_fovy_deg = 80.0;
  b.offscreen_width_px = 1280;
  b.offscreen_height_px = 960;
  b.timestep_s = 0.0025;
  ASSERT_NE(sceneKey(a), sceneKey(b));
  forgetCompiledMjcf();  // whatever earlier tests of this process compiled
  SceneCache cache;
  const std::size_t before = mjcfCompilations();
  const auto sa = cache.get(a);
  const std::size_t first = mjcfCompilations() - before;
  EXPECT_GE(first, 2u);  // the render model and the physics model
  const auto sb = cache.get(b);
  EXPECT_EQ(mjcfCompilations() - before, first);  // b's text is a's: nothing compiled
  EXPECT_EQ(cache.compilations(), 2u);             // two scenes all the same
  EXPECT_NE(sa->physicsModel(), sb->physicsModel());
  EXPECT_EQ(sb->physicsModel()->opt.timestep, 0.0025);
  EXPECT_EQ(sb->renderModel()->vis.global.offwidth, 1280);
  EXPECT_EQ(sa->physicsModel()->opt.timestep, a.timestep_s);  // a's own settings are untouched
  EXPECT_EQ(sb->split(), sa->split());
  EXPECT_EQ(sb->listedContactPairs(), sa->listedContactPairs());

  // b from copies flies bit for bit as b compiled from its text again.
  World copied(b, sb);
  EXPECT_GE(forgetCompiledMjcf(), 1u);
  const std::size_t again = mjcfCompilations();
  World compiled(b);
  EXPECT_EQ(mjcfCompilations() - again, first);
  ASSERT_NE(copied.model(), compiled.model());
  EXPECT_EQ(copied.model()->nbuffer, compiled.model()->nbuffer);
  EXPECT_TRUE(flyAlike(copied, compiled, 2000));
}

TEST(SceneCache, AnotherTextIsCompiledAgain) {
  WorldParams a = sceneParams("mountain");
  a.terrain.peak_height_m = 6.375;
  forgetCompiledMjcf();
  SceneCache cache;
  cache.get(a);
  const std::size_t before = mjcfCompilations();
  WorldParams c = a;
  c.scene = "flat";
  c.terrain = TerrainParams{};
  cache.get(c);
  EXPECT_GE(mjcfCompilations() - before, 2u);
}
