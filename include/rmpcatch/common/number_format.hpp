#pragma once
// The one number formatter: every number the project writes as text (results
// tables, summaries, logs, MJCF models, the resolved configuration, messages
// about values) goes through these, with std::to_chars: no locale, no printf
// format parsing, and by the standard's definition the same text as printf's
// %.Ng / %.Nf (tests/common/test_number_format.cpp compares them).
#include <string>

namespace rmpcatch {

/// Significant digits of results.csv, series.csv, summary.md, log.csv and of
/// the numbers in messages.
inline constexpr int kTableDigits = 10;
/// Significant digits that read back bit-equal (keys that compare parameters).
inline constexpr int kExactDigits = 17;

/// `x` with `significant` significant digits, as printf's "%.<significant>g";
/// "nan" for every NaN.
std::string formatNumber(double x, int significant = kTableDigits);
/// formatNumber appended to `out` (the log writer's hot path: no temporary).
void appendNumber(std::string& out, double x, int significant = kTableDigits);
/// `x` with `decimals` digits after the point, as printf's "%.<decimals>f".
std::string formatFixed(double x, int decimals);
/// The shortest text that reads back as exactly `x` (std::to_chars without a precision).
std::string formatShortest(double x);

}  // namespace rmpcatch
