// The compiled-model file cache (rmpcatch/sim/model_file_cache.hpp): a model
// loaded from it is the freshly compiled one array for array; a short, damaged
// or foreign file is compiled over, never read; two processes writing one
// entry at once leave a whole file that every reader loads.
#include <gtest/gtest.h>
#include <mujoco/mjxmacro.h>

#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "rmpcatch/sim/compiled_scene.hpp"
#include "rmpcatch/sim/model_file_cache.hpp"

using namespace rmpcatch::sim;
namespace fs = std::filesystem;

namespace {

// Points the cache at a new empty folder for one test; off again after it
// (tests/model_cache_off.cpp: off in every test executable).
class CacheFolder {
 public:
  explicit CacheFolder(const std::string& name)
      : dir_(fs::temp_directory_path() / ("rmpcatch_model_cache_" + name + "_" + std::to_string(getpid()))) {
    fs::remove_all(dir_);
    setenv("RMPCATCH_MODEL_CACHE", dir_.c_str(), 1);
    forgetCompiledMjcf();
  }
  ~CacheFolder() {
    setenv("RMPCATCH_MODEL_CACHE", "off", 1);
    forgetCompiledMjcf();
    fs::remove_all(dir_);
  }
  const fs::path& dir() const { return dir_; }
  // The folder's entries, by name (model files and anything else).
  std::vector<std::string> entries() const {
    std::vector<std::string> names;
    std::error_code ec;
    for (const auto& e : fs::directory_iterator(dir_, ec)) names.push_back(e.path().filename().string());
    return names;
  }
  fs::path onlyModelFile() const {
    const auto names = entries();
    EXPECT_EQ(names.size(), 1u);
    return names.empty() ? fs::path() : dir_ / names.front();
  }

 private:
  fs::path dir_;
};

// Every size, option and array of the two models equal, byte for byte.
::testing::AssertionResult sameModel(const mjModel* a, const mjModel* b) {
#define X(name) \
  if (a->name != b->name) return ::testing::AssertionFailure() << #name << " " << a->name << " != " << b->name;
  MJMODEL_INTS
#undef X
  if (std::memcmp(&a->opt, &b->opt, sizeof a->opt) != 0) return ::testing::AssertionFailure() << "opt differs";
  if (std::memcmp(&a->vis, &b->vis, sizeof a->vis) != 0) return ::testing::AssertionFailure() << "vis differs";
  if (std::memcmp(&a->stat, &b->stat, sizeof a->stat) != 0) return ::testing::AssertionFailure() << "stat differs";
  MJMODEL_POINTERS_PREAMBLE(a)
  int arrays = 0;
#define X(type, name, nr, nc)                                                                       \
  ++arrays;                                                                                         \
  if (std::memcmp(a->name, b->name, sizeof(type) * static_cast<std::size_t>(a->nr) * (nc)) != 0) { \
    return ::testing::AssertionFailure() << "array " << #name << " differs";                       \
  }
  MJMODEL_POINTERS
#undef X
  return ::testing::AssertionSuccess() << arrays << " arrays equal";
}

::testing::AssertionResult sameScene(const CompiledScene& a, const CompiledScene& b) {
  if (a.split() != b.split() || a.whyNotSplit() != b.whyNotSplit()) return ::testing::AssertionFailure() << "split differs";
  if (a.listedContactPairs() != b.listedContactPairs()) return ::testing::AssertionFailure() << "contact pairs differ";
  const auto render = sameModel(a.renderModel(), b.renderModel());
  if (!render) return ::testing::AssertionFailure() << "render model: " << render.message();
  const auto physics = sameModel(a.physicsModel(), b.physicsModel());
  if (!physics) return ::testing::AssertionFailure() << "physics model: " << physics.message();
  return ::testing::AssertionSuccess();
}

WorldParams mountain(double peak_m) {
  WorldParams p;
  p.scene = "mountain";
  p.terrain.type = "hill";
  p.terrain.peak_height_m = peak_m;
  return p;
}

// The scene compiled from its text with the cache off.
std::unique_ptr<CompiledScene> freshlyCompiled(const WorldParams& p) {
  const char* was = std::getenv("RMPCATCH_MODEL_CACHE");
  const std::string saved = was ? was : "off";
  setenv("RMPCATCH_MODEL_CACHE", "off", 1);
  forgetCompiledMjcf();
  const std::size_t before = mjcfCompilations();
  auto scene = std::make_unique<CompiledScene>(p);
  EXPECT_GE(mjcfCompilations() - before, 1u);
  setenv("RMPCATCH_MODEL_CACHE", saved.c_str(), 1);
  forgetCompiledMjcf();
  return scene;
}

std::string readBytes(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

void writeBytes(const fs::path& p, const std::string& bytes) {
  std::ofstream(p, std::ios::binary | std::ios::trunc) << bytes;
}

}  // namespace

TEST(ModelFileCache, ALoadedSceneIsTheFreshlyCompiledOneArrayForArray) {
  CacheFolder folder("equal");
  std::vector<WorldParams> scenes{WorldParams{}, mountain(5.875)};
  scenes[0].scene = "flat";
  WorldParams net = scenes[0];
  net.net_physics.enabled = true;
  net.target_collision = true;
  scenes.push_back(net);
  WorldParams single = scenes[1];
  single.separate_render_model = false;
  scenes.push_back(single);
  for (const WorldParams& p : scenes) {
    SCOPED_TRACE(sceneKey(p));
    const auto counts = modelCacheCounts();
    const std::size_t compiled = mjcfCompilations();
    CompiledScene cold(p);  // compiles and stores
    EXPECT_GE(mjcfCompilations() - compiled, 1u);
    EXPECT_EQ(modelCacheCounts().misses - counts.misses, 1u);
    EXPECT_EQ(modelCacheCounts().stores - counts.stores, 1u);
    forgetCompiledMjcf();
    const std::size_t before_warm = mjcfCompilations();
    CompiledScene warm(p);  // loads
    EXPECT_EQ(mjcfCompilations(), before_warm);
    EXPECT_EQ(modelCacheCounts().hits - counts.hits, 1u);
    EXPECT_EQ(warm.split(), p.separate_render_model);
    const auto fresh = freshlyCompiled(p);
    EXPECT_TRUE(sameScene(warm, *fresh));
    EXPECT_TRUE(sameScene(cold, *fresh));
  }
  EXPECT_EQ(folder.entries().size(), scenes.size());
}

TEST(ModelFileCache, AShortDamagedOrForeignFileIsCompiledOverNeverRead) {
  CacheFolder folder("damaged");
  const WorldParams p = mountain(5.625);
  { CompiledScene first(p); }
  const fs::path file = folder.onlyModelFile();
  const std::string good = readBytes(file);
  ASSERT_GT(good.size(), 1000u);
  // Another text's whole, valid file under this text's name.
  const fs::path other_dir = folder.dir() / "other";
  setenv("RMPCATCH_MODEL_CACHE", other_dir.c_str(), 1);
  forgetCompiledMjcf();
  { CompiledScene other(mountain(5.5)); }
  setenv("RMPCATCH_MODEL_CACHE", folder.dir().c_str(), 1);
  const std::string foreign = readBytes(fs::directory_iterator(other_dir)->path());
  fs::remove_all(other_dir);

  std::string flipped = good;
  flipped[flipped.size() / 2] = static_cast<char>(flipped[flipped.size() / 2] ^ 0x10);
  std::string bad_digest = good;
  bad_digest.back() = static_cast<char>(bad_digest.back() ^ 1);
  const std::vector<std::pair<std::string, std::string>> damages{
      {"empty", ""},           {"magic only", good.substr(0, 16)}, {"half", good.substr(0, good.size() / 2)},
      {"one bit", flipped},    {"digest", bad_digest},             {"another text's", foreign},
      {"longer", good + "x"}};
  const auto fresh = freshlyCompiled(p);
  for (const auto& [what, bytes] : damages) {
    SCOPED_TRACE(what);
    writeBytes(file, bytes);
    forgetCompiledMjcf();
    const auto counts = modelCacheCounts();
    const std::size_t compiled = mjcfCompilations();
    CompiledScene scene(p);
    EXPECT_GE(mjcfCompilations() - compiled, 1u);
    EXPECT_EQ(modelCacheCounts().rejected - counts.rejected, 1u);
    EXPECT_TRUE(sameScene(scene, *fresh));
    EXPECT_TRUE(readBytes(file) == good);  // the compilation stored a whole file again
  }
}

TEST(ModelFileCache, OffOrUnwritableCompilesAndStoresNothing) {
  CacheFolder folder("off");
  setenv("RMPCATCH_MODEL_CACHE", "off", 1);
  EXPECT_EQ(modelCacheDirectory(), "");
  { CompiledScene s(mountain(5.25)); }
  EXPECT_FALSE(fs::exists(folder.dir()));
  // A file where the folder should be: nothing stored, the scene still compiles.
  writeBytes(folder.dir(), "not a folder");
  setenv("RMPCATCH_MODEL_CACHE", folder.dir().c_str(), 1);
  forgetCompiledMjcf();
  const auto counts = modelCacheCounts();
  { CompiledScene s(mountain(5.25)); }
  EXPECT_EQ(modelCacheCounts().stores, counts.stores);
  fs::remove(folder.dir());
}

TEST(ModelFileCache, TwoProcessesWritingOneEntryAtOnceLeaveAWholeFileEveryReadLoads) {
  CacheFolder folder("concurrent");
  const WorldParams p = mountain(5.125);
  const CompiledScene scene(p);
  const std::string key = "a test key " + std::to_string(getpid());
  int go[2];
  ASSERT_EQ(pipe(go), 0);
  std::vector<pid_t> children;
  for (int c = 0; c < 2; ++c) {
    const pid_t pid = fork();
    ASSERT_GE(pid, 0);
    if (pid == 0) {
      close(go[1]);
      char byte;
      if (read(go[0], &byte, 1) != 0) _exit(2);  // both start when the parent closes the pipe
      bool ok = true;
      for (int i = 0; i < 8 && ok; ++i) {
        ok = storeModels(key, scene.renderModel(), scene.physicsModel(), "why " + std::to_string(c));
        // Whatever the other process writes meanwhile, the entry is whole.
        const auto loaded = loadStoredModels(key);
        ok = ok && loaded && sameModel(loaded->render, scene.renderModel()) &&
             sameModel(loaded->physics, scene.physicsModel()) && loaded->why_not_split.rfind("why ", 0) == 0;
        if (loaded && loaded->physics != loaded->render) mj_deleteModel(loaded->physics);
        if (loaded) mj_deleteModel(loaded->render);
      }
      _exit(ok ? 0 : 1);
    }
    children.push_back(pid);
  }
  close(go[0]);
  close(go[1]);
  for (pid_t pid : children) {
    int status = 0;
    ASSERT_EQ(waitpid(pid, &status, 0), pid);
    EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << "status " << status;
  }
  EXPECT_EQ(folder.entries().size(), 2u);  // the test key's file and the scene's own, no temporary left
  const auto loaded = loadStoredModels(key);
  ASSERT_TRUE(loaded);
  EXPECT_TRUE(sameModel(loaded->render, scene.renderModel()));
  EXPECT_TRUE(sameModel(loaded->physics, scene.physicsModel()));
  mj_deleteModel(loaded->physics);
  mj_deleteModel(loaded->render);
}
