// MuJoCo fatal errors at the World boundary: a SimulationError from the call
// that hit it, the process and other worlds (in this or another thread) fly on;
// an error outside any World call still exits at once, without a prompt.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <thread>

#include <unistd.h>

#include "rmpcatch/sim/world.hpp"
#include "sim/small_stack_scene.hpp"

using namespace rmpcatch;
using namespace rmpcatch::sim;
namespace fs = std::filesystem;

namespace {

/// The small-stack scene in a folder of this process's own: ctest runs each
/// test of this file as a process of its own, in parallel, and a shared folder
/// let one process rewrite the files while another compiled them.
std::string smallStackScene() {
  struct Folder {
    fs::path dir = fs::temp_directory_path() / ("rmpcatch_small_stack_" + std::to_string(::getpid()));
    std::string scene = test_util::writeSmallStackScene(dir);
    ~Folder() {
      std::error_code ec;
      fs::remove_all(dir, ec);
    }
  };
  static const Folder folder;
  return folder.scene;
}

/// Drops the carrier (motors off) from 0.5 m; returns the error text, or "" if
/// it came to rest on the ground without one.
std::string dropOntoGround(World& w) {
  w.reset(Vec3(0, 0, 0.5), 0.0, Vec3(0, 0, 15));
  try {
    for (int i = 0; i < 2000; ++i) w.step();
  } catch (const SimulationError& e) {
    return e.what();
  }
  return "";
}

bool hovers(World& w, int steps) {
  w.reset(Vec3(0, 0, 10), 0.0, Vec3(0, 0, 15));
  w.setHoverThrust();
  RotorArray hover;
  hover.fill(w.vehicle().mass_kg * w.vehicle().gravity_mps2 / kNumRotors);
  w.setRotorCommands(hover);
  for (int i = 0; i < steps; ++i) w.step();
  return std::fabs(w.carrierState().p_world.z() - 10.0) < 1e-6 && !w.diverged();
}

}  // namespace

TEST(WorldErrors, StackOverflowAtGroundContactIsASimulationErrorAndTheWorldStaysFailed) {
  WorldParams p;
  p.model_file = smallStackScene();
  World w(p);  // compiles: the stack is only too small for contacts
  EXPECT_FALSE(w.failed());
  const std::string err = dropOntoGround(w);
  EXPECT_EQ(err.rfind("MuJoCo error: ", 0), 0u) << err;
  EXPECT_NE(err.find("Stack overflow"), std::string::npos) << err;
  EXPECT_EQ(err.find('\n'), std::string::npos) << err;
  EXPECT_TRUE(w.failed());
  EXPECT_EQ(w.data()->pstack, 0);  // the data was reset
  EXPECT_THROW(w.step(), SimulationError);
  EXPECT_THROW(w.reset(Vec3(0, 0, 10), 0.0, Vec3(0, 0, 15)), SimulationError);

  // The process lives on, and a new world flies normally.
  World ok(WorldParams{});
  EXPECT_TRUE(hovers(ok, 500));
  EXPECT_EQ(dropOntoGround(ok), "");
  EXPECT_TRUE(ok.carrierTouchesTerrain());
}

TEST(WorldErrors, AnErrorInOneThreadLeavesTheWorldsOfOtherThreadsFlying) {
  WorldParams small;
  small.model_file = smallStackScene();
  std::string err_a, err_b;
  bool hovered = false;
  std::thread a([&] {
    World w(small);
    err_a = dropOntoGround(w);
  });
  std::thread b([&] {
    World w(small);
    err_b = dropOntoGround(w);
  });
  std::thread c([&] {
    World w(WorldParams{});
    hovered = hovers(w, 20000);
  });
  a.join();
  b.join();
  c.join();
  EXPECT_NE(err_a.find("Stack overflow"), std::string::npos) << err_a;
  EXPECT_NE(err_b.find("Stack overflow"), std::string::npos) << err_b;
  EXPECT_TRUE(hovered);
}

TEST(WorldErrorsDeathTest, AnErrorOutsideAnyWorldCallPrintsOneLineAndExitsThree) {
  GTEST_FLAG_SET(death_test_style, "threadsafe");
  EXPECT_EXIT(
      {
        installMujocoHandlers();
        mju_error("boom\nsecond line");
      },
      ::testing::ExitedWithCode(3), "rmpcatch: fatal MuJoCo error: boom second line");
}
