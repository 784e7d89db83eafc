#include "uavtb/core/atomic_file.h"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

namespace uavtb {
namespace {

TEST(AtomicFileTest, WritesWholeFileAndLeavesNoTemp) {
  const auto dir = std::filesystem::temp_directory_path() / "uavtb_atomic_test";
  std::filesystem::create_directories(dir);
  const auto path = dir / "a.txt";
  ASSERT_TRUE(WriteFileAtomic(path, "hello\n").ok());
  ASSERT_TRUE(WriteFileAtomic(path, "second\n").ok());
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  EXPECT_EQ(ss.str(), "second\n");
  EXPECT_FALSE(std::filesystem::exists(TempPathFor(path)));
  std::filesystem::remove_all(dir);
}

TEST(AtomicFileTest, FailsOnMissingDirectory) {
  EXPECT_FALSE(WriteFileAtomic("/nonexistent_dir_uavtb/x.txt", "x").ok());
}

}  // namespace
}  // namespace uavtb
