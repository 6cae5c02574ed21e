#pragma once
// Reading a recorded flight (target.path recorded, issue 23) from a CSV file
// into the plain arrays the sim layer fits (sim::Recording). The first line
// names the columns; the time column is in seconds (any origin), positions in
// metres. Every problem is a one-line ConfigError "FILE:LINE: message".
#include <string>
#include <vector>

#include "rmpcatch/sim/recorded_track.hpp"

namespace rmpcatch::config {

struct RecordingColumns {
  std::string time = "timestamp";
  std::string x = "tx", y = "ty", z = "tz";
  /// The quaternion's columns (x, y, z, w), or empty: with names, a file that
  /// has all four gives attitudes, one that has none of them gives none.
  std::vector<std::string> quaternion = {"qx", "qy", "qz", "qw"};
};

/// Parses "time,x,y,z" or "time,x,y,z,qx,qy,qz,qw" (column names, comma separated).
/// Throws std::invalid_argument naming what is wrong.
RecordingColumns parseRecordingColumns(const std::string& names);

/// Reads `file`: at least 2 samples, every value finite, times strictly
/// increasing with no step longer than max_gap_s, quaternions non-zero.
sim::Recording readRecordingCsv(const std::string& file, const RecordingColumns& columns, double max_gap_s);

}  // namespace rmpcatch::config
