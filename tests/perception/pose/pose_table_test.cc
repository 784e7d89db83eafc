// Pose look-up table: the paper's grids, every Database-2 render finding its
// own entry, tilt in all quadrants, scale and range, per-object look-up, and
// the file: round trip and bad files.
#include "uavtb/perception/pose/pose_table.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <numbers>
#include <string>

#include "support/leader_shapes.h"
#include "uavtb/core/atomic_file.h"

namespace uavtb::perception {
namespace {

constexpr double kDeg = std::numbers::pi / 180;
constexpr int kMaskSize = 128;
constexpr double kPxPerUnit = 90;

std::unique_ptr<PoseTable> EmptyTable(double reference_range_m = 0) {
  PoseTableOptions options;
  options.reference_range_m = reference_range_m;
  return std::move(CreatePoseTable(options)).value();
}

std::unique_ptr<PoseTable> Database2Table() {
  auto table = EmptyTable(25);
  for (const PoseAngles& a : GridPoses(kDatabase2Grid)) {
    EXPECT_TRUE(table->Add(0, a, test::ProjectAirframe(a, kMaskSize, kPxPerUnit)).ok());
  }
  return table;
}

std::filesystem::path TempFile(const std::string& name) {
  return std::filesystem::path(::testing::TempDir()) / name;
}

TEST(PoseGrid, DatabasesOfThePaper) {
  const std::vector<PoseAngles> db1 = GridPoses(kDatabase1Grid);
  ASSERT_EQ(db1.size(), 1331u);
  EXPECT_EQ(GridAnglesDeg(kDatabase1Grid),
            (std::vector<double>{0, 4, 8, 12, 16, 20, 24, 28, 32, 36, 40}));
  EXPECT_EQ(db1[1].roll_deg, 4);  // roll fastest
  EXPECT_EQ(db1[11].yaw_deg, 4);
  EXPECT_EQ(db1[121].pitch_deg, 4);
  EXPECT_EQ(db1.back().pitch_deg, 40);
  EXPECT_EQ(db1.back().yaw_deg, 40);
  EXPECT_EQ(db1.back().roll_deg, 40);
  const std::vector<PoseAngles> db2 = GridPoses(kDatabase2Grid);
  ASSERT_EQ(db2.size(), 343u);
  EXPECT_EQ(GridAnglesDeg(kDatabase2Grid), (std::vector<double>{0, 6, 12, 18, 24, 30, 36}));
}

TEST(PoseTable, EveryDatabase2RenderFindsItsOwnEntry) {
  const auto table = Database2Table();
  ASSERT_EQ(table->entries().size(), 343u);
  for (size_t i = 0; i < table->entries().size(); ++i) {
    const PoseEntry& e = table->entries()[i];
    const PoseEstimate p =
        table->Lookup(test::ProjectAirframe(e.angles, kMaskSize, kPxPerUnit), kAnyObject);
    ASSERT_TRUE(p.found);
    EXPECT_EQ(p.entry, i);
    EXPECT_EQ(p.distance, 0.0);
    EXPECT_EQ(p.angles.pitch_deg, e.angles.pitch_deg);
    EXPECT_EQ(p.angles.yaw_deg, e.angles.yaw_deg);
    EXPECT_EQ(p.angles.roll_deg, e.angles.roll_deg);
    EXPECT_EQ(p.scale, 1.0);
    EXPECT_EQ(p.range_m, 25.0);
    EXPECT_EQ(p.in_plane_rad, 0.0);
  }
}

// A fighter's plan view, nose up, is long along the fuselage: its major axis
// is vertical (+90 deg). Rotated by angles in every quadrant, including the
// +-45 deg where mu20 = mu02 and the turns past +-90 deg where the tilt wraps.
TEST(PoseTable, TiltAndInPlaneRotationInEveryQuadrant) {
  const auto table = EmptyTable();
  const cv::Mat upright = test::DrawShape(test::Shape::kFighter, 300, 200);
  ASSERT_TRUE(table->Add(0, {}, upright).ok());
  const double theta = table->entries()[0].theta_rad;
  EXPECT_NEAR(theta, 90 * kDeg, 0.5 * kDeg);  // nose up: a vertical major axis
  for (const double angle : {-170.0, -135.0, -100.0, -80.0, -45.0, -30.0, -10.0, 0.0, 15.0, 45.0,
                             60.0, 89.0, 91.0, 120.0, 135.0, 160.0}) {
    const PoseEstimate p = table->Lookup(test::RotateScale(upright, angle, 1.0), kAnyObject);
    ASSERT_TRUE(p.found);
    const double expected_tilt = InPlaneRotationRad(theta + angle * kDeg, 0);
    EXPECT_NEAR(InPlaneRotationRad(p.tilt_rad, expected_tilt), 0, 1 * kDeg) << angle << " deg";
    EXPECT_GT(p.tilt_rad, -90 * kDeg);
    EXPECT_LE(p.tilt_rad, 90 * kDeg);
    EXPECT_NEAR(InPlaneRotationRad(p.in_plane_rad, angle * kDeg), 0, 1 * kDeg) << angle << " deg";
  }
}

TEST(PoseTable, InPlaneRotationWrapsToAHalfTurn) {
  EXPECT_NEAR(InPlaneRotationRad(80 * kDeg, -80 * kDeg), -20 * kDeg, 1e-12);
  EXPECT_NEAR(InPlaneRotationRad(-80 * kDeg, 80 * kDeg), 20 * kDeg, 1e-12);
  EXPECT_NEAR(InPlaneRotationRad(45 * kDeg, -45 * kDeg), 90 * kDeg, 1e-12);
  EXPECT_NEAR(InPlaneRotationRad(-45 * kDeg, 45 * kDeg), 90 * kDeg, 1e-12);
  EXPECT_NEAR(InPlaneRotationRad(10 * kDeg, 10 * kDeg), 0, 1e-12);
}

// Scaling the mask by s scales its area by s^2: scale = 1 / s^2 and the
// range R0 / s.
TEST(PoseTable, ScaleAndRangeFromArea) {
  const auto table = EmptyTable(20);
  const cv::Mat reference = test::DrawShape(test::Shape::kAirliner, 320, 120);
  ASSERT_TRUE(table->Add(0, {}, reference).ok());
  for (const double s : {0.5, 0.8, 1.25, 2.0}) {
    const PoseEstimate p = table->Lookup(test::RotateScale(reference, 30, s), kAnyObject);
    ASSERT_TRUE(p.found);
    EXPECT_NEAR(p.scale, 1 / (s * s), 0.02 / (s * s)) << "x" << s;
    EXPECT_NEAR(p.range_m, 20 / s, 0.01 * 20 / s) << "x" << s;
  }
  EXPECT_DOUBLE_EQ(RangeFromScale(20, 0.25), 10);
  EXPECT_EQ(RangeFromScale(20, 0), 0);
  EXPECT_EQ(EmptyTable(0)->options().reference_range_m, 0);
}

TEST(PoseTable, LookupWithinOneObject) {
  const auto table = EmptyTable();
  const cv::Mat delta = test::DrawShape(test::Shape::kDelta, 200, 120);
  const cv::Mat airliner = test::DrawShape(test::Shape::kAirliner, 200, 120);
  ASSERT_TRUE(table->Add(3, {0, 0, 0}, delta).ok());
  ASSERT_TRUE(table->Add(7, {10, 20, 30}, airliner).ok());
  EXPECT_EQ(table->Lookup(delta, kAnyObject).object_index, 3);
  const PoseEstimate p = table->Lookup(delta, 7);
  EXPECT_EQ(p.object_index, 7);
  EXPECT_EQ(p.angles.yaw_deg, 20);
  EXPECT_GT(p.distance, 0);
  EXPECT_FALSE(table->Lookup(delta, 5).found);
  EXPECT_FALSE(table->Lookup(cv::Mat(), kAnyObject).found);
  EXPECT_FALSE(table->Add(-1, {}, delta).ok());
  EXPECT_FALSE(table->Add(0, {}, cv::Mat::zeros(20, 20, CV_8UC1)).ok());
  EXPECT_FALSE(table->AddEntry({0, {}, {1.0, 2.0}, 0, 100}).ok());  // wrong length
}

TEST(PoseTable, SaveAndLoadRoundTrip) {
  PoseTableOptions options;
  options.signature.kind = MomentKind::kHu;
  options.reference_range_m = 12.5;
  auto table = std::move(CreatePoseTable(options)).value();
  for (const PoseAngles& a : GridPoses({0, 10, 3})) {
    ASSERT_TRUE(table->Add(2, a, test::ProjectAirframe(a, kMaskSize, kPxPerUnit)).ok());
  }
  const std::filesystem::path path = TempFile("leader_pose_table.bin");
  ASSERT_TRUE(SavePoseTable(*table, path).ok());
  EXPECT_FALSE(std::filesystem::exists(TempPathFor(path)));
  StatusOr<std::unique_ptr<PoseTable>> loaded = LoadPoseTable(path);
  ASSERT_TRUE(loaded.ok()) << loaded.status().message();
  const PoseTable& copy = **loaded;
  EXPECT_EQ(copy.options().signature.kind, MomentKind::kHu);
  EXPECT_EQ(copy.options().reference_range_m, 12.5);
  ASSERT_EQ(copy.entries().size(), table->entries().size());
  for (size_t i = 0; i < copy.entries().size(); ++i) {
    const PoseEntry& a = table->entries()[i];
    const PoseEntry& b = copy.entries()[i];
    EXPECT_EQ(a.object_index, b.object_index);
    EXPECT_EQ(a.angles.roll_deg, b.angles.roll_deg);
    EXPECT_EQ(a.theta_rad, b.theta_rad);
    EXPECT_EQ(a.m00, b.m00);
    EXPECT_EQ(a.signature, b.signature);
  }
  const cv::Mat query = test::ProjectAirframe({10, 20, 0}, kMaskSize, kPxPerUnit);
  EXPECT_EQ(copy.Lookup(query, kAnyObject).entry, table->Lookup(query, kAnyObject).entry);
  EXPECT_EQ(copy.Lookup(query, kAnyObject).distance, 0.0);
}

std::string ReadAll(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

void WriteAll(const std::filesystem::path& path, const std::string& bytes) {
  std::ofstream(path, std::ios::binary) << bytes;
}

// Each bad file's error names the file and says what is wrong.
void ExpectLoadError(const std::filesystem::path& path, const std::string& what) {
  StatusOr<std::unique_ptr<PoseTable>> loaded = LoadPoseTable(path);
  ASSERT_FALSE(loaded.ok()) << what;
  EXPECT_NE(loaded.status().message().find(path.string()), std::string::npos)
      << loaded.status().message();
  EXPECT_NE(loaded.status().message().find(what), std::string::npos) << loaded.status().message();
}

TEST(PoseTable, BadFilesAreReportedWithTheirName) {
  auto table = EmptyTable();
  for (const PoseAngles& a : GridPoses({0, 10, 2})) {
    ASSERT_TRUE(table->Add(0, a, test::ProjectAirframe(a, kMaskSize, kPxPerUnit)).ok());
  }
  const std::filesystem::path good = TempFile("leader_good.bin");
  ASSERT_TRUE(SavePoseTable(*table, good).ok());
  const std::string bytes = ReadAll(good);

  ExpectLoadError(TempFile("leader_missing.bin"), "cannot open");
  const std::filesystem::path bad = TempFile("leader_bad.bin");
  WriteAll(bad, "not a table at all");
  ExpectLoadError(bad, "not a pose table");
  WriteAll(bad, bytes.substr(0, bytes.size() - 5));
  ExpectLoadError(bad, "bytes, the file has");
  WriteAll(bad, bytes.substr(0, 20));
  ExpectLoadError(bad, "truncated header");
  std::string version = bytes;
  version[8] = 9;
  WriteAll(bad, version);
  ExpectLoadError(bad, "format version 9");
  std::string order = bytes;
  order[8 + 4 + 4 + 4] = 99;  // the Zernike order
  WriteAll(bad, order);
  ExpectLoadError(bad, "bad options");
  // The third entry's m00 (after its index and four doubles) set to -1.
  std::string m00 = bytes;
  const size_t header = 8 + 4 + 5 * 4 + 2 * 8 + 2 * 8;
  const size_t entry = 4 + 5 * 8 + 36 * 8;
  const double minus_one = -1;
  std::memcpy(m00.data() + header + 2 * entry + 4 + 4 * 8, &minus_one, sizeof(double));
  WriteAll(bad, m00);
  ExpectLoadError(bad, "entry 2: pose_table: m00 must be > 0");
}

}  // namespace
}  // namespace uavtb::perception
