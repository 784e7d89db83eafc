// The fixture of the loader tests (the shipped scenarios load with the
// values they promise, and every class of input error is one message naming
// the file, the exact line and the full key path): a scratch folder with a
// world and a template, a data root of its own, and kValid, a small valid
// scenario the error cases edit.
#pragma once

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <numbers>
#include <sstream>

#include "uavtb/scenarios/loader.h"

namespace uavtb::scenarios {

namespace fs = std::filesystem;

const fs::path kSourceDir(UAVTB_SOURCE_DIR);

inline std::string ReadFile(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// Heading of the horizontal direction a -> b, degrees.
inline double HeadingDeg(const Vec3& a, const Vec3& b) {
  return std::atan2(b.y() - a.y(), b.x() - a.x()) * 180.0 / std::numbers::pi;
}

// A valid scenario; the line numbers in the expected messages below refer to it.
constexpr char kValid[] = R"(name: test-run
duration: 30
world: world.xml
vehicle_template: quad.xml
vehicles:
  - name: leader
    start: {position: [0, 0, 30]}
    path:
      - {position: [100, 0, 30], speed: 6}
  - name: follower
    start:
      position: [-20, 0, 30]
      yaw_deg: 0
cameras:
  - name: nose
    vehicle: follower
    fovy_deg: 60
    rate_hz: 15
    perception:
      target: leader
controllers:
  - type: formation
    vehicle: follower
    camera: nose
events:
  - {type: camera_blackout, camera: follower/nose, from: 10, to: 12}
expectations:
  - {metric: formation_error_rms, max: 1.5}
)";

// Each test gets a folder holding the files kValid names (world.xml, quad.xml)
// and its own data root, so messages that list searched paths are exact.
class LoaderTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    // A parameterised test's name holds a '/' ("Name/3"): one folder, not
    // a folder in a folder that TearDown would leave behind.
    std::string name = info->name();
    std::replace(name.begin(), name.end(), '/', '_');
    dir_ = fs::temp_directory_path() /
           ("uavtb_loader_test_" + std::to_string(::getpid()) + "_" + name);
    data_ = dir_ / "data";
    fs::create_directories(data_ / "worlds");
    Write(dir_ / "world.xml", "<mujoco/>\n");
    Write(dir_ / "quad.xml", "<mujoco/>\n");
    if (const char* old = std::getenv("UAVTB_DATA_DIR")) old_data_dir_ = old;
    ::setenv("UAVTB_DATA_DIR", data_.c_str(), 1);
  }
  void TearDown() override {
    if (old_data_dir_) {
      ::setenv("UAVTB_DATA_DIR", old_data_dir_->c_str(), 1);
    } else {
      ::unsetenv("UAVTB_DATA_DIR");
    }
    fs::remove_all(dir_);
  }

  static void Write(const fs::path& p, const std::string& text) { std::ofstream(p) << text; }

  StatusOr<Scenario> Load(const std::string& text) {
    return LoadScenarioText(text, "s.yaml", dir_);
  }
  // The message for an invalid scenario (empty and a test failure if it loads).
  std::string Error(const std::string& text) {
    const StatusOr<Scenario> s = Load(text);
    EXPECT_FALSE(s.ok()) << "loaded:\n" << text;
    return s.ok() ? std::string() : s.status().message();
  }
  // Replaces the first `from` in `text` by `to`.
  static void Replace(std::string& text, const std::string& from, const std::string& to) {
    const std::size_t pos = text.find(from);
    EXPECT_NE(pos, std::string::npos) << from;
    if (pos != std::string::npos) text.replace(pos, from.size(), to);
  }
  // kValid with the first `from` replaced by `to`.
  static std::string Valid(const std::string& from, const std::string& to) {
    std::string text = kValid;
    Replace(text, from, to);
    return text;
  }

  fs::path dir_, data_;
  std::optional<std::string> old_data_dir_;
};

}  // namespace uavtb::scenarios
