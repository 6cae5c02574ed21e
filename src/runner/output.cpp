#include "rmpcatch/runner/output.hpp"

#include <fcntl.h>
#include <stdio.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <vector>

namespace fs = std::filesystem;

namespace rmpcatch::runner {


void writeFileAtomic(const std::string& path, const std::string& content) {
  const std::string tmp = path + ".tmp." + std::to_string(::getpid());
  std::FILE* f = std::fopen(tmp.c_str(), "wb");
  if (!f) throw std::runtime_error(path + ": cannot write (" + std::strerror(errno) + ")");
  const bool ok = std::fwrite(content.data(), 1, content.size(), f) == content.size() && std::fflush(f) == 0 &&
                  ::fsync(::fileno(f)) == 0;
  const bool closed = std::fclose(f) == 0;
  if (!ok || !closed || std::rename(tmp.c_str(), path.c_str()) != 0) {
    std::remove(tmp.c_str());
    throw std::runtime_error(path + ": write failed (" + std::strerror(errno) + ")");
  }
}

bool readWholeFile(const std::string& path, std::string& out) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return false;
  std::ostringstream ss;
  ss << in.rdbuf();
  if (in.bad()) return false;
  out = ss.str();
  return true;
}

std::string recordedPath(const std::string& path) {
  if (path.empty()) return path;
  std::error_code ec;
  const fs::path p = fs::weakly_canonical(fs::absolute(path, ec), ec);
  if (ec) return path;
  std::vector<fs::path> roots;
#ifdef RMPCATCH_SOURCE_DIR
  roots.emplace_back(RMPCATCH_SOURCE_DIR);
#endif
  roots.push_back(fs::current_path(ec));
  for (const fs::path& r : roots) {
    const fs::path root = fs::weakly_canonical(r, ec);
    if (ec || root.empty()) continue;
    const fs::path rel = p.lexically_relative(root);
    if (!rel.empty() && *rel.begin() != "..") return rel.string();
  }
  return path;
}

nlohmann::json yamlToJson(const YAML::Node& n) {
  switch (n.Type()) {
    case YAML::NodeType::Map: {
      nlohmann::json j = nlohmann::json::object();
      for (auto it = n.begin(); it != n.end(); ++it) j[it->first.as<std::string>()] = yamlToJson(it->second);
      return j;
    }
    case YAML::NodeType::Sequence: {
      nlohmann::json j = nlohmann::json::array();
      for (auto it = n.begin(); it != n.end(); ++it) j.push_back(yamlToJson(*it));
      return j;
    }
    case YAML::NodeType::Scalar: {
      const std::string& s = n.Scalar();
      if (n.Tag() == "!") return s;  // quoted in the YAML: a string
      if (s == "true" || s == "True") return true;
      if (s == "false" || s == "False") return false;
      if (s == "null" || s == "~") return nullptr;
      char* end = nullptr;
      errno = 0;
      const long long i = std::strtoll(s.c_str(), &end, 10);
      if (!s.empty() && *end == '\0' && errno == 0) return i;
      if (!s.empty() && s.find_first_not_of("0123456789") == std::string::npos) {
        errno = 0;
        const unsigned long long u = std::strtoull(s.c_str(), &end, 10);  // 2^63 ... 2^64 - 1: seeds
        if (*end == '\0' && errno == 0) return static_cast<std::uint64_t>(u);
      }
      const double d = std::strtod(s.c_str(), &end);
      if (!s.empty() && *end == '\0' && std::isfinite(d)) return d;
      return s;
    }
    default:
      return nullptr;
  }
}



// --- locks and flight folders ---------------------------------------------------

namespace {

std::string errnoText() { return std::strerror(errno); }

/// The pid an exclusive holder wrote into the lock file ("" when none).
std::string lockHolder(int fd) {
  char buf[32] = {};
  const ssize_t n = ::pread(fd, buf, sizeof buf - 1, 0);
  std::string s(buf, n > 0 ? static_cast<std::size_t>(n) : 0);
  while (!s.empty() && (s.back() == '\n' || s.back() == ' ')) s.pop_back();
  return s.find_first_not_of("0123456789") == std::string::npos ? s : std::string();
}

/// `dir` as an absolute, normalised path without a trailing separator.
fs::path normalisedFolder(const std::string& dir) {
  fs::path p = fs::absolute(fs::path(dir)).lexically_normal();
  if (p.filename().empty()) p = p.parent_path();
  return fs::weakly_canonical(p);
}

void syncFolder(const fs::path& dir) {
  const int fd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd >= 0) {
    ::fsync(fd);
    ::close(fd);
  }
}

}  // namespace

FileLock::FileLock(const std::string& lock_path, const std::string& what, Mode mode, bool remove_on_release)
    : path_(lock_path), mode_(mode), remove_(remove_on_release) {
  for (int attempt = 0; attempt < 1000; ++attempt) {
    const int fd = ::open(lock_path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
    if (fd < 0) throw std::runtime_error(what + ": cannot create its lock file " + lock_path + " (" + errnoText() + ")");
    if (::flock(fd, (mode == Mode::kExclusive ? LOCK_EX : LOCK_SH) | LOCK_NB) != 0) {
      const int e = errno;
      const std::string holder = lockHolder(fd);
      ::close(fd);
      if (e == EWOULDBLOCK) {
        throw FolderBusy(what + ": in use by another rmpcatch process (" +
                         (holder.empty() ? std::string("reading it") : "pid " + holder) +
                         "); wait for it to end or choose another folder");
      }
      throw std::runtime_error(what + ": cannot lock " + lock_path + " (" + std::strerror(e) + ")");
    }
    if (remove_) {
      // The holder before us may have unlinked the file between our open and
      // our lock: then the lock is on a file nobody else will look at.
      struct stat held {}, named {};
      if (::fstat(fd, &held) != 0 || ::stat(lock_path.c_str(), &named) != 0 || held.st_ino != named.st_ino ||
          held.st_dev != named.st_dev) {
        ::close(fd);
        continue;
      }
    }
    fd_ = fd;
    if (mode_ == Mode::kExclusive) {
      const std::string pid = std::to_string(::getpid()) + "\n";
      if (::ftruncate(fd_, 0) != 0 || ::pwrite(fd_, pid.data(), pid.size(), 0) != static_cast<ssize_t>(pid.size())) {
        // The lock holds without the pid; only the message of a second writer is poorer.
      }
    }
    return;
  }
  throw std::runtime_error(what + ": cannot lock " + lock_path + " (it keeps being replaced)");
}

FileLock::~FileLock() {
  if (fd_ < 0) return;
  if (mode_ == Mode::kExclusive && ::ftruncate(fd_, 0) != 0) {
  }
  if (remove_) ::unlink(path_.c_str());
  ::close(fd_);  // releases the lock
}

std::unique_ptr<FileLock> lockResultsFolder(const std::string& dir, FileLock::Mode mode) {
  const std::string path = (fs::path(dir) / kFolderLockFile).string();
  if (mode == FileLock::Mode::kShared && ::access(dir.c_str(), W_OK) != 0 && !fs::exists(path)) {
    return nullptr;  // a folder we may only read: no lock file can be made, and we write nothing
  }
  return std::make_unique<FileLock>(path, dir, mode);
}

bool folderIsEmpty(const std::string& dir) {
  std::error_code ec;
  for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
    if (it->path().filename() != kFolderLockFile) return false;
  }
  return true;
}

FlightFolder::FlightFolder(const std::string& dir, bool replace) : dir_(dir) {
  if (dir.empty()) throw std::runtime_error("flight folder: empty path");
  const fs::path target = normalisedFolder(dir);
  const std::string name = target.filename().string();
  if (name.empty() || name == "." || name == "..") throw std::runtime_error(dir + ": not a folder name to write a flight into");
  target_ = target.string();
  const fs::path parent = target.parent_path();
  std::error_code ec;
  fs::create_directories(parent, ec);
  if (ec) throw std::runtime_error(dir + ": cannot create output folder (" + ec.message() + ")");
  lock_ = std::make_unique<FileLock>((parent / ("." + name + ".lock")).string(), dir, FileLock::Mode::kExclusive, true);

  if (fs::exists(target, ec) && !fs::is_directory(target, ec)) throw FolderTaken(dir + ": exists and is not a folder");
  if (!replace && fs::exists(target / "summary.json", ec)) {
    throw FolderTaken(dir + ": already holds a flight (summary.json); choose another --out or pass --force");
  }
  if (!replace && fs::is_directory(target, ec) && !fs::is_empty(target, ec)) {
    throw FolderTaken(dir + ": is not empty and holds no flight; choose another --out, or pass --force to replace it");
  }
  // Under the lock, a staging folder of this name is a dead process's.
  const std::string stale = "." + name + ".partial-";
  for (fs::directory_iterator it(parent, ec), end; !ec && it != end; it.increment(ec)) {
    if (it->path().filename().string().rfind(stale, 0) == 0) {
      std::error_code rm;
      fs::remove_all(it->path(), rm);
    }
  }
  staging_ = (parent / (stale + std::to_string(::getpid()))).string();
  fs::create_directory(staging_, ec);
  if (ec) throw std::runtime_error(dir + ": cannot create the staging folder " + staging_ + " (" + ec.message() + ")");
}

std::unique_ptr<FlightFolder> FlightFolder::tryClaim(const std::string& dir) {
  std::error_code ec;
  if (fs::exists(fs::path(dir) / "summary.json", ec)) return nullptr;
  try {
    return std::make_unique<FlightFolder>(dir, false);
  } catch (const FolderBusy&) {
    return nullptr;
  } catch (const FolderTaken&) {
    return nullptr;
  }
}

FlightFolder::~FlightFolder() {
  if (!committed_ && !staging_.empty()) {
    std::error_code ec;
    fs::remove_all(staging_, ec);
  }
}

void FlightFolder::commit() {
  if (committed_) return;
  const fs::path target(target_);
  std::error_code ec;
  syncFolder(staging_);
  const bool vacant = !fs::exists(target, ec) || (fs::is_directory(target, ec) && fs::is_empty(target, ec));
  if (vacant) {
    if (std::rename(staging_.c_str(), target_.c_str()) != 0) {
      throw std::runtime_error(dir_ + ": cannot move the flight into place (" + errnoText() + ")");
    }
  } else if (::renameat2(AT_FDCWD, staging_.c_str(), AT_FDCWD, target_.c_str(), RENAME_EXCHANGE) == 0) {
    fs::remove_all(staging_, ec);  // now the earlier flight
  } else {
    // A file system without the atomic exchange: move the earlier flight aside
    // first, so that one of the two is complete at every moment.
    const std::string aside = staging_ + ".old";
    if (std::rename(target_.c_str(), aside.c_str()) != 0 || std::rename(staging_.c_str(), target_.c_str()) != 0) {
      const std::string why = errnoText();
      if (!fs::exists(target, ec)) std::rename(aside.c_str(), target_.c_str());
      throw std::runtime_error(dir_ + ": cannot replace the earlier flight (" + why + ")");
    }
    fs::remove_all(aside, ec);
  }
  committed_ = true;
  syncFolder(target.parent_path());
}

}  // namespace rmpcatch::runner
