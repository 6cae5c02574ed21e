#pragma once
// SHA-256 (FIPS 180-4) of a byte string: the names of the compiled-model files
// (sim/model_file_cache) and the checksum that tells a whole file from a
// truncated or damaged one. tests/common/test_sha256.cpp checks it against the
// standard's test vectors.
#include <array>
#include <cstdint>
#include <string>
#include <string_view>

namespace rmpcatch {

using Sha256Digest = std::array<std::uint8_t, 32>;

Sha256Digest sha256(std::string_view bytes);
/// The digest as 64 lower-case hex digits.
std::string sha256Hex(std::string_view bytes);

}  // namespace rmpcatch
