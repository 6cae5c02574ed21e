#include "rmpcatch/sim/model_file_cache.hpp"

#include <fcntl.h>
#include <link.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <string_view>
#include <system_error>
#include <vector>

#include "rmpcatch/common/sha256.hpp"

namespace rmpcatch::sim {

namespace {

namespace fs = std::filesystem;

constexpr char kMagic[] = "RMPCATCH-MODELS2";  // 16 bytes, no terminator written
constexpr std::size_t kMagicSize = sizeof kMagic - 1;
constexpr std::size_t kDigestSize = sizeof(std::uint64_t);
constexpr const char* kSuffix = ".mjc";

std::atomic<std::size_t> g_hits{0}, g_misses{0}, g_rejected{0}, g_stores{0};

// The GNU build id of the loaded object that holds `address`, or whose file
// name contains `name_part`; "" when it has none.
struct BuildIdQuery {
  std::uintptr_t address = 0;
  const char* name_part = nullptr;
  std::string id;
};

bool holds(const dl_phdr_info* info, const BuildIdQuery& q) {
  if (q.name_part) return info->dlpi_name && std::strstr(info->dlpi_name, q.name_part);
  for (int i = 0; i < info->dlpi_phnum; ++i) {
    const ElfW(Phdr)& ph = info->dlpi_phdr[i];
    const std::uintptr_t start = info->dlpi_addr + ph.p_vaddr;
    if (ph.p_type == PT_LOAD && q.address >= start && q.address < start + ph.p_memsz) return true;
  }
  return false;
}

std::string noteBuildId(const dl_phdr_info* info) {
  static const char* digits = "0123456789abcdef";
  for (int i = 0; i < info->dlpi_phnum; ++i) {
    const ElfW(Phdr)& ph = info->dlpi_phdr[i];
    if (ph.p_type != PT_NOTE) continue;
    const auto* p = reinterpret_cast<const unsigned char*>(info->dlpi_addr + ph.p_vaddr);
    const unsigned char* end = p + ph.p_memsz;
    while (p + sizeof(ElfW(Nhdr)) <= end) {
      const auto* note = reinterpret_cast<const ElfW(Nhdr)*>(p);
      const unsigned char* name = p + sizeof(ElfW(Nhdr));
      const unsigned char* desc = name + ((note->n_namesz + 3) & ~3u);
      if (note->n_type == NT_GNU_BUILD_ID && note->n_namesz == 4 && std::memcmp(name, "GNU", 4) == 0) {
        std::string hex;
        for (unsigned k = 0; k < note->n_descsz && desc + k < end; ++k) {
          hex += digits[desc[k] >> 4];
          hex += digits[desc[k] & 15];
        }
        return hex;
      }
      p = desc + ((note->n_descsz + 3) & ~3u);
    }
  }
  return "";
}

int onObject(dl_phdr_info* info, std::size_t, void* data) {
  auto* q = static_cast<BuildIdQuery*>(data);
  if (!holds(info, *q)) return 0;
  q->id = noteBuildId(info);
  return 1;
}

std::string buildId(std::uintptr_t address, const char* name_part) {
  BuildIdQuery q;
  q.address = address;
  q.name_part = name_part;
  dl_iterate_phdr(onObject, &q);
  return q.id;
}

// What else the models depend on: MuJoCo's version and the layout of its
// structures, and the builds of this code (which edits the text and derives
// the physics model) and of libmujoco. "" when this build has no build id.
const std::string& buildStamp() {
  static const std::string stamp = [] {
    const std::string own = buildId(reinterpret_cast<std::uintptr_t>(&buildStamp), nullptr);
    if (own.empty()) return std::string();
    return "rmpcatch compiled models 1\nmujoco " + std::to_string(mj_version()) + " header " +
           std::to_string(mjVERSION_HEADER) + " sizes " + std::to_string(sizeof(mjtNum)) + " " +
           std::to_string(sizeof(mjModel)) + " " + std::to_string(sizeof(mjOption)) + " " +
           std::to_string(sizeof(mjVisual)) + " " + std::to_string(sizeof(mjStatistic)) + "\nbuild " + own +
           " libmujoco " + buildId(0, "libmujoco") + "\n";
  }();
  return stamp;
}

// A 64-bit checksum of a file's bytes, four independent multiply-rotate lanes
// of 8-byte words (xxHash64's round): ~10 MB of models in a few ms, where
// SHA-256 took ~50 ms. Not a guard against a forger (the folder is the user's
// own), but a damaged or half-written file differs with odds of 2^-64.
std::uint64_t checksum(const char* p, std::size_t n) {
  constexpr std::uint64_t k1 = 0x9e3779b185ebca87ULL, k2 = 0xc2b2ae3d27d4eb4fULL, k3 = 0x165667b19e3779f9ULL;
  const auto round = [&](std::uint64_t acc, std::uint64_t w) {
    acc += w * k2;
    acc = (acc << 31) | (acc >> 33);
    return acc * k1;
  };
  std::uint64_t lane[4] = {k1 + k2, k2, 0, 0 - k1};
  std::size_t i = 0;
  for (; n - i >= 32; i += 32) {
    for (int l = 0; l < 4; ++l) {
      std::uint64_t w;
      std::memcpy(&w, p + i + 8 * l, 8);
      lane[l] = round(lane[l], w);
    }
  }
  std::uint64_t h = n * k3;
  for (int l = 0; l < 4; ++l) h = round(h ^ round(0, lane[l]), k3);
  for (; i < n; ++i) h = round(h, static_cast<unsigned char>(p[i]) + 1);
  h ^= h >> 33;
  h *= k2;
  h ^= h >> 29;
  return h;
}

void putSize(std::string& out, std::uint64_t n) { out.append(reinterpret_cast<const char*>(&n), sizeof n); }

void putBlock(std::string& out, const std::string& bytes) {
  putSize(out, bytes.size());
  out += bytes;
}

std::string savedModel(const mjModel* m) {
  std::string bytes(static_cast<std::size_t>(mj_sizeModel(m)), '\0');
  mj_saveModel(m, nullptr, bytes.data(), static_cast<int>(bytes.size()));
  return bytes;
}

// Reads the blocks of a checked file in order; false past its end.
struct BlockReader {
  const char* bytes;
  std::size_t at;
  std::size_t end;
  bool next(std::string_view* block) {
    std::uint64_t n = 0;
    if (end - at < sizeof n) return false;
    std::memcpy(&n, bytes + at, sizeof n);
    at += sizeof n;
    if (end - at < n) return false;
    *block = std::string_view(bytes + at, n);
    at += n;
    return true;
  }
};

// A model from mj_saveModel's bytes (checked: written by this very build),
// read by mj_loadModel from a one-file VFS that points at the bytes where they
// lie. Not mj_defaultVFS + mj_makeEmptyFileVFS: those zero the 2 MB mjVFS and
// copy the bytes (a few MB of textures) once more, as much as the load itself.
mjModel* modelFromBytes(std::string_view bytes) {
  if (bytes.size() > 0x7fffffff) return nullptr;
  const std::unique_ptr<mjVFS, void (*)(void*)> vfs(static_cast<mjVFS*>(std::malloc(sizeof(mjVFS))), std::free);
  if (!vfs) return nullptr;
  vfs->nfile = 1;
  std::strcpy(vfs->filename[0], "model.mjb");  // the name as mj_makeEmptyFileVFS keeps it
  vfs->filesize[0] = static_cast<int>(bytes.size());
  vfs->filedata[0] = const_cast<char*>(bytes.data());  // read only by mj_loadModel; never freed by MuJoCo here
  return mj_loadModel("model.mjb", vfs.get());
}

// A whole file, mapped read-only (the page cache's own pages: no copy).
class MappedFile {
 public:
  explicit MappedFile(const std::string& path) {
    const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
    if (fd < 0) return;
    struct stat st {};
    if (::fstat(fd, &st) == 0 && st.st_size > 0) {
      void* p = ::mmap(nullptr, static_cast<std::size_t>(st.st_size), PROT_READ, MAP_PRIVATE | MAP_POPULATE, fd, 0);
      if (p != MAP_FAILED) {
        data_ = static_cast<const char*>(p);
        size_ = static_cast<std::size_t>(st.st_size);
      }
    }
    opened_ = true;
    ::close(fd);
  }
  ~MappedFile() {
    if (data_) ::munmap(const_cast<char*>(data_), size_);
  }
  MappedFile(const MappedFile&) = delete;
  MappedFile& operator=(const MappedFile&) = delete;
  bool opened() const { return opened_; }  ///< the file exists (it may be empty)
  const char* data() const { return data_; }
  std::size_t size() const { return size_; }

 private:
  bool opened_ = false;
  const char* data_ = nullptr;
  std::size_t size_ = 0;
};

// The models of a whole, checked file of `full_key`; nullopt otherwise.
std::optional<StoredModels> parseFile(const MappedFile& file, const std::string& full_key) {
  const char* bytes = file.data();
  if (file.size() < kMagicSize + kDigestSize || std::memcmp(bytes, kMagic, kMagicSize) != 0) return std::nullopt;
  const std::size_t body = file.size() - kDigestSize;
  const std::uint64_t sum = checksum(bytes, body);
  if (std::memcmp(&sum, bytes + body, kDigestSize) != 0) return std::nullopt;
  BlockReader r{bytes, kMagicSize, body};
  std::string_view key, why, render, physics;
  if (!r.next(&key) || !r.next(&why) || !r.next(&render) || !r.next(&physics) || r.at != body) return std::nullopt;
  if (key != full_key) return std::nullopt;
  StoredModels m;
  m.why_not_split = std::string(why);
  m.render = modelFromBytes(render);
  m.physics = physics.empty() ? m.render : modelFromBytes(physics);
  if (!m.render || !m.physics) {
    if (m.physics && m.physics != m.render) mj_deleteModel(m.physics);
    if (m.render) mj_deleteModel(m.render);
    return std::nullopt;
  }
  return m;
}

bool writeAll(int fd, const std::string& bytes) {
  std::size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t n = ::write(fd, bytes.data() + done, bytes.size() - done);
    if (n <= 0) return false;
    done += static_cast<std::size_t>(n);
  }
  return true;
}

// Keeps the kMaxModelFiles files used last (a hit renews a file's time) and
// removes temporary files a killed writer left over an hour ago.
void prune(const std::string& dir) {
  std::error_code ec;
  std::vector<std::pair<fs::file_time_type, fs::path>> files;
  const auto now = fs::file_time_type::clock::now();
  for (const auto& e : fs::directory_iterator(dir, ec)) {
    const std::string name = e.path().filename().string();
    const auto when = fs::last_write_time(e.path(), ec);
    if (ec) continue;
    if (name.rfind(".tmp.", 0) == 0 && now - when > std::chrono::hours(1)) fs::remove(e.path(), ec);
    if (name.size() > 4 && name.compare(name.size() - 4, 4, kSuffix) == 0) files.emplace_back(when, e.path());
  }
  if (files.size() <= kMaxModelFiles) return;
  std::sort(files.begin(), files.end());
  for (std::size_t i = 0; i + kMaxModelFiles < files.size(); ++i) fs::remove(files[i].second, ec);
}

}  // namespace

std::string modelCacheDirectory() {
  const char* set = std::getenv("RMPCATCH_MODEL_CACHE");
  if (set && std::strcmp(set, "off") == 0) return "";
  if (buildStamp().empty()) return "";
  if (set && *set) return set;
  if (const char* xdg = std::getenv("XDG_CACHE_HOME"); xdg && *xdg == '/') return std::string(xdg) + "/rmpcatch/models";
  if (const char* home = std::getenv("HOME"); home && *home) return std::string(home) + "/.cache/rmpcatch/models";
  return "";
}

std::string storedModelsPath(const std::string& key) {
  const std::string dir = modelCacheDirectory();
  return dir.empty() ? "" : dir + "/" + sha256Hex(buildStamp() + key) + kSuffix;
}

std::optional<StoredModels> loadStoredModels(const std::string& key) {
  const std::string path = storedModelsPath(key);
  if (path.empty()) return std::nullopt;
  const MappedFile file(path);
  if (!file.opened()) {
    ++g_misses;
    return std::nullopt;
  }
  auto models = parseFile(file, buildStamp() + key);
  if (!models) {
    ++g_rejected;
    return std::nullopt;
  }
  ::utimensat(AT_FDCWD, path.c_str(), nullptr, 0);  // used now: pruned last
  ++g_hits;
  return models;
}

bool storeModels(const std::string& key, const mjModel* render, const mjModel* physics, const std::string& why_not_split) {
  const std::string path = storedModelsPath(key);
  if (path.empty()) return false;
  std::string bytes(kMagic, kMagicSize);
  putBlock(bytes, buildStamp() + key);
  putBlock(bytes, why_not_split);
  putBlock(bytes, savedModel(render));
  putBlock(bytes, physics == render ? std::string() : savedModel(physics));
  const std::uint64_t sum = checksum(bytes.data(), bytes.size());
  bytes.append(reinterpret_cast<const char*>(&sum), sizeof sum);

  const std::string dir = modelCacheDirectory();
  std::error_code ec;
  fs::create_directories(dir, ec);
  std::string tmp = dir + "/.tmp." + fs::path(path).filename().string() + ".XXXXXX";
  const int fd = ::mkstemp(tmp.data());
  if (fd < 0) return false;
  const bool written = writeAll(fd, bytes);
  if (::close(fd) != 0 || !written || std::rename(tmp.c_str(), path.c_str()) != 0) {
    ::unlink(tmp.c_str());
    return false;
  }
  ++g_stores;
  prune(dir);
  return true;
}

ModelCacheCounts modelCacheCounts() { return {g_hits.load(), g_misses.load(), g_rejected.load(), g_stores.load()}; }

}  // namespace rmpcatch::sim
