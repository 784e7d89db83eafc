#include "uavtb/core/sha256.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

namespace uavtb {
namespace {

// FIPS 180-4 / NIST CSRC example vectors.
TEST(Sha256, KnownAnswers) {
  EXPECT_EQ(Sha256Hex(""), "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
  EXPECT_EQ(Sha256Hex("abc"), "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
  EXPECT_EQ(Sha256Hex("abcdbcdecdefdefgefghfghighijhijkijkljklmklmnlmnomnopnopq"),
            "248d6a61d20638b8e5c026930c3e6039a33ce45964ff2167f6ecedd419db06c1");
  EXPECT_EQ(Sha256Hex(std::string(1000000, 'a')),
            "cdc76e5c9914fb9281a1c7e284d73e67f1809a48a497200e046d39ccc7112cd0");
}

TEST(Sha256, IncrementalEqualsOneShotAcrossBlockBoundaries) {
  std::string data;
  for (int i = 0; i < 300; ++i) data += static_cast<char>(i * 7 + 3);
  for (size_t split : {0, 1, 55, 56, 63, 64, 65, 127, 128, 299}) {
    Sha256 s;
    s.Update(std::string_view(data).substr(0, split));
    s.Update(std::string_view(data).substr(split));
    EXPECT_EQ(s.Hex(), Sha256Hex(data)) << split;
  }
}

TEST(Sha256, FileDigestAndMissingFile) {
  const auto path = std::filesystem::temp_directory_path() / "uavtb_sha256_test.bin";
  {
    std::ofstream(path, std::ios::binary) << "abc";
  }
  auto h = Sha256File(path);
  ASSERT_TRUE(h.ok());
  EXPECT_EQ(h.value(), Sha256Hex("abc"));
  std::filesystem::remove(path);
  auto missing = Sha256File(path);
  ASSERT_FALSE(missing.ok());
  EXPECT_NE(missing.status().message().find("uavtb_sha256_test.bin"), std::string::npos);
}

}  // namespace
}  // namespace uavtb
