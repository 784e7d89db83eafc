#include "uavtb/workflows/json_file.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

namespace uavtb::workflows {
namespace {

namespace fs = std::filesystem;

class JsonFileTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("uavtb_json_file_" + std::to_string(::getpid()));
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

TEST_F(JsonFileTest, WrittenFilesReadBackInKeyOrderWithATrailingNewline) {
  Json j;
  j["zeta"] = 1;
  j["alpha"] = {1.5, "two"};
  ASSERT_TRUE(WriteJsonFile(dir_ / "a.json", j).ok());
  std::ifstream in(dir_ / "a.json");
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_EQ(text, j.dump(2) + "\n");
  StatusOr<Json> back = ReadJsonFile(dir_ / "a.json");
  ASSERT_TRUE(back.ok()) << back.status().message();
  EXPECT_EQ(back.value(), j);
  EXPECT_EQ(back->begin().key(), "zeta");
  // Atomic: nothing but the file itself is left behind.
  EXPECT_EQ(std::distance(fs::directory_iterator(dir_), fs::directory_iterator()), 1);
}

TEST_F(JsonFileTest, ErrorsNameTheFile) {
  StatusOr<Json> missing = ReadJsonFile(dir_ / "none.json");
  ASSERT_FALSE(missing.ok());
  EXPECT_EQ(missing.status().message(), (dir_ / "none.json").string() + ": not found");
  std::ofstream(dir_ / "bad.json") << "{\"a\": ";
  StatusOr<Json> bad = ReadJsonFile(dir_ / "bad.json");
  ASSERT_FALSE(bad.ok());
  EXPECT_EQ(bad.status().message().rfind((dir_ / "bad.json").string() + ": not JSON: ", 0), 0u)
      << bad.status().message();
}

}  // namespace
}  // namespace uavtb::workflows
