// SHA-256 (FIPS 180-4), for the checksums in dataset manifests
// (docs/datagen.md). Incremental: Update() any number of times, then Hex().
#pragma once

#include <array>
#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>

#include "uavtb/core/status.h"

namespace uavtb {

class Sha256 {
 public:
  Sha256();
  void Update(std::string_view bytes);
  // The digest as 64 lowercase hex digits; the object is spent afterwards.
  std::string Hex();

 private:
  void Block(const unsigned char* p);
  std::array<std::uint32_t, 8> h_;
  std::array<unsigned char, 64> buf_{};
  std::size_t buf_len_ = 0;
  std::uint64_t total_bytes_ = 0;
};

std::string Sha256Hex(std::string_view bytes);
// Digest of a file's contents; an error names the file.
StatusOr<std::string> Sha256File(const std::filesystem::path& path);

}  // namespace uavtb
