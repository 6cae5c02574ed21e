#pragma once
// Writing results: files appear complete or not at all (temp file + rename),
// a flight folder appears whole or not at all (a staging folder renamed into
// place), a results folder that already holds a flight is never overwritten
// unless asked, and one folder has one writer at a time (flock).
#include <nlohmann/json.hpp>
#include <yaml-cpp/yaml.h>

#include <memory>
#include <stdexcept>
#include <string>

namespace rmpcatch::runner {

/// Writes `content` to `path` atomically: a temporary file in the same folder,
/// flushed, then renamed over `path`. Throws std::runtime_error on failure.
void writeFileAtomic(const std::string& path, const std::string& content);

/// Reads the whole file at `path` into `out`; false when it cannot be opened or read.
bool readWholeFile(const std::string& path, std::string& out);

/// Another process holds the lock of a results folder. One line naming the
/// folder and the holder's pid.
class FolderBusy : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// A flight folder that already holds a flight (or other files) and may not be replaced.
class FolderTaken : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// An advisory lock (flock(2)) on the file `lock_path`, held for the object's
/// life and released by the kernel on any exit, kill -9 included. Exclusive:
/// one writer; shared: readers, kept out while a writer holds it. Never waits:
/// a lock another process holds is a FolderBusy error at once naming `what`.
/// The exclusive holder writes its pid into the file (and clears it on release)
/// so that the error can name it. With `remove_on_release` the file is unlinked
/// when released (a lock taken on a file that was unlinked meanwhile is taken
/// again on the new one, so two holders never both believe they hold it).
class FileLock {
 public:
  enum class Mode { kExclusive, kShared };
  FileLock(const std::string& lock_path, const std::string& what, Mode mode, bool remove_on_release = false);
  ~FileLock();
  FileLock(const FileLock&) = delete;
  FileLock& operator=(const FileLock&) = delete;
  int fd() const { return fd_; }

 private:
  std::string path_;
  int fd_ = -1;
  Mode mode_;
  bool remove_;
};

/// The name of a campaign folder's lock file (inside the folder, kept).
inline constexpr const char* kFolderLockFile = ".rmpcatch.lock";

/// Locks the campaign results folder `dir` (which must exist): exclusive for
/// `campaign`, `--resume` and the output of `merge`, shared for merge's inputs.
std::unique_ptr<FileLock> lockResultsFolder(const std::string& dir, FileLock::Mode mode);

/// True when `dir` holds nothing but (possibly) its lock file.
bool folderIsEmpty(const std::string& dir);

/// One flight's output folder, claimed for the life of the object. The flight
/// is written into a staging folder beside it (`.NAME.partial-PID`) and
/// commit() renames that into place, replacing an earlier flight only when
/// asked, so the folder holds one whole flight or what it held before; an
/// object destroyed uncommitted (an error, a signal) removes its staging folder.
/// The claim is a lock file beside the folder (`.NAME.lock`, removed on
/// release): a second writer of the same folder fails at once (FolderBusy).
class FlightFolder {
 public:
  /// Claims `dir`. Throws FolderBusy when another process writes it,
  /// FolderTaken when it already holds a flight (summary.json) or other files
  /// and `replace` is false, std::runtime_error when it cannot be created.
  FlightFolder(const std::string& dir, bool replace);
  /// Claims `dir` if it is free and holds no flight and nothing else; null otherwise.
  static std::unique_ptr<FlightFolder> tryClaim(const std::string& dir);
  ~FlightFolder();
  FlightFolder(const FlightFolder&) = delete;
  FlightFolder& operator=(const FlightFolder&) = delete;

  const std::string& dir() const { return dir_; }
  /// Where the flight's files are written until commit().
  const std::string& staging() const { return staging_; }
  /// Moves the staging folder into place (atomically exchanging it with an
  /// earlier flight's folder when replacing, which is then removed).
  void commit();

 private:
  std::string dir_;      ///< as the caller named it (messages)
  std::string target_;   ///< the same folder, absolute and normalised
  std::string staging_;
  std::unique_ptr<FileLock> lock_;
  bool committed_ = false;
};

/// A path as results record it: relative to the repository (the source tree
/// this binary was built from, or the working directory's) when inside it, so
/// that records read the same on every machine; otherwise as given.
std::string recordedPath(const std::string& path);

/// YAML → JSON with typed scalars (numbers, booleans, null, strings).
nlohmann::json yamlToJson(const YAML::Node& node);

}  // namespace rmpcatch::runner
