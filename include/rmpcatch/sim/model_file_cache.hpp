#pragma once
// Compiled MuJoCo models kept on disk across processes (README "Compiled-model
// cache"). An embedded scene's MJCF text compiles into a render and a physics
// model (compiled_scene.cpp); each campaign run used to compile its scenes anew
// (~40 % of a one-flight run's start-up, docs/PERFORMANCE.md). The models of a
// text are saved with mj_saveModel into one file named by the SHA-256 of the
// key: the whole text (every file of the scene, all in MuJoCo's VFS: nothing
// read from disk), the split switch, MuJoCo's version, the layout of its
// structures and the build ids of this code's binary and of libmujoco. A later
// process loads them with mj_loadModel instead of compiling: the same arrays
// bit for bit (tests/sim/test_model_file_cache.cpp).
//
// The file holds the whole key, which is compared on loading (a hash collision
// cannot give another text's models), and ends in a 64-bit checksum of all
// before it: a short, damaged or foreign file is ignored (and replaced by the
// next compilation), never read into MuJoCo. Written to a temporary file and renamed:
// readers see a whole file or none, whatever else writes at once.
//
// Where: $RMPCATCH_MODEL_CACHE (a folder, or `off`), else
// $XDG_CACHE_HOME/rmpcatch/models, else $HOME/.cache/rmpcatch/models. The
// folder keeps the kMaxFiles files used last. Off without a home folder or
// where the build has no build id (then nothing tells two builds apart).
#include <mujoco/mujoco.h>

#include <cstddef>
#include <optional>
#include <string>

namespace rmpcatch::sim {

/// Files the cache folder keeps (the least recently used beyond are removed).
inline constexpr std::size_t kMaxModelFiles = 64;

/// The cache folder in use now (read from the environment at each call), "" when off.
std::string modelCacheDirectory();

/// The models of one MJCF text as compiled, owned by whoever holds them (mj_deleteModel).
struct StoredModels {
  mjModel* render = nullptr;
  mjModel* physics = nullptr;  ///< == render when one model serves both
  std::string why_not_split;
};

/// The models stored under `key` (an MJCF text and its switches), or nullopt:
/// cache off, no file, or a file of another key, build or MuJoCo, short or damaged.
std::optional<StoredModels> loadStoredModels(const std::string& key);
/// Saves the models under `key` (temporary file + rename); false when it could
/// not (cache off, folder not writable, disk full): never throws, never fails a run.
bool storeModels(const std::string& key, const mjModel* render, const mjModel* physics, const std::string& why_not_split);
/// The file `key`'s models are stored in ("" when the cache is off).
std::string storedModelsPath(const std::string& key);

/// What this process's cache did so far (for tests and benchmarks).
struct ModelCacheCounts {
  std::size_t hits = 0;      ///< models loaded from a file
  std::size_t misses = 0;    ///< no file for the key
  std::size_t rejected = 0;  ///< a file there, but short, damaged or of another key
  std::size_t stores = 0;    ///< files written
};
ModelCacheCounts modelCacheCounts();

}  // namespace rmpcatch::sim
