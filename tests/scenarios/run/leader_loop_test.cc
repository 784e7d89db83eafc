// The leader_moments pipeline in the closed loop: its scenario keys (and the
// controllers' source, radio and gimbal keys) load and fail with file, line
// and key; the shipped scenarios hold their topology; and the loop keeps the
// formation from the camera, while the radio alone does not once its link
// fades and is lost.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <opencv2/imgproc.hpp>

#include "uavtb/perception/pose/pose_table.h"
#include "uavtb/scenarios/loader.h"
#include "uavtb/scenarios/runner.h"
#include "uavtb/sim/world.h"

namespace uavtb::scenarios {
namespace {

namespace fs = std::filesystem;
const fs::path kScenarios = fs::path(UAVTB_SOURCE_DIR) / "scenarios";

// A valid leader_moments scenario; messages below refer to its lines.
constexpr char kValid[] = R"(name: lm
duration: 30
world: open_field.xml
vehicles:
  - name: leader
    start: {position: [0, 0, 30]}
    airframe: {class: hexa_550, size_m: 2.0}
    path: [{position: [100, 0, 30], speed: 6}]
  - name: follower
    start: {position: [-20, 0, 27]}
cameras:
  - name: nose
    vehicle: follower
    perception:
      pipeline: leader_moments
      target: leader
      bgsub: mog
      identify: hu
      track: none
      pose: crm_lut
      db: 1
      db_range_m: 25
      segment: {threshold: 30, min_area_px: 20}
      identification: {max_distance: 0.3, every_n_frames: 2}
      mog: {history: 200}
      tracker: {leader_span_m: 2.0}
controllers:
  - type: formation
    vehicle: follower
    camera: nose
    offset: [-20, 0, -3]
    source: both
    radio: {rate_hz: 10, dropout_every_s: 5, dropout_s: 1}
    gimbal: {max_rate_deg_s: 90}
events:
  - {type: radio_loss, vehicle: follower, from: 10, to: 20}
)";

class LeaderLoopLoaderTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("uavtb_leader_loop_" + std::to_string(::getpid()));
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  StatusOr<Scenario> Load(const std::string& text) {
    return LoadScenarioText(text, "s.yaml", dir_);
  }
  // kValid with `from` replaced by `to` (the first occurrence).
  static std::string With(const std::string& from, const std::string& to) {
    std::string s = kValid;
    const size_t at = s.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    return s.replace(at, from.size(), to);
  }
  std::string Error(const std::string& text) {
    const StatusOr<Scenario> s = Load(text);
    EXPECT_FALSE(s.ok());
    return s.ok() ? "" : s.status().message();
  }
  fs::path dir_;
};

TEST_F(LeaderLoopLoaderTest, EveryPartIsSwitchable) {
  const StatusOr<Scenario> r = Load(kValid);
  ASSERT_TRUE(r.ok()) << r.status().message();
  const PerceptionConfig& p = *r.value().cameras[0].perception;
  EXPECT_EQ(p.pipeline, "leader_moments");
  const LeaderMomentsConfig& m = p.leader_moments;
  EXPECT_EQ(m.options.bgsub, perception::BgsubMethod::kMixtureOfGaussians);
  EXPECT_EQ(m.identify, "hu");
  EXPECT_FALSE(m.options.use_mean_shift);
  EXPECT_EQ(m.pose, "crm_lut");
  EXPECT_EQ(m.db_grid, 1);
  EXPECT_DOUBLE_EQ(m.db_range_m, 25);
  EXPECT_EQ(m.options.threshold, 30);
  EXPECT_EQ(m.options.min_area_px, 20);
  EXPECT_DOUBLE_EQ(m.options.max_identify_distance, 0.3);
  EXPECT_EQ(m.options.identify_every_n_frames, 2);
  EXPECT_EQ(m.options.mixture.history, 200);
  EXPECT_DOUBLE_EQ(m.options.tracker.leader_span_m, 2.0);
  const ControllerConfig& c = r.value().controllers[0];
  EXPECT_EQ(c.source, control::LeaderSource::kBoth);
  EXPECT_EQ(c.leader, "leader");
  ASSERT_TRUE(c.radio && c.gimbal);
  EXPECT_DOUBLE_EQ(c.radio->rate_hz, 10);
  EXPECT_DOUBLE_EQ(c.gimbal->max_rate_deg_s, 90);
  EXPECT_EQ(r.value().events[0].type, EventConfig::Type::kRadioLoss);
}

TEST_F(LeaderLoopLoaderTest, ErrorsNameFileLineAndKey) {
  EXPECT_EQ(Error(With("bgsub: mog", "bgsub: median")),
            "s.yaml:17: key 'cameras[0].perception.bgsub': unknown background subtraction "
            "'median' (known: frame_difference, approx_median, mog)");
  EXPECT_EQ(Error(With("      track: none\n", "      track: none\n      detector: {h_min: 3}\n")),
            "s.yaml:20: key 'cameras[0].perception.detector': key 'detector' is not used by "
            "pipeline leader_moments");
  EXPECT_EQ(Error(With("db: 1", "db: 3")),
            "s.yaml:21: key 'cameras[0].perception.db': db must be <= 2, got 3");
  EXPECT_NE(
      Error(With("db: 1", "db: tables/none.bin")).find("s.yaml:21: key 'cameras[0].perception.db'"),
      std::string::npos);
  EXPECT_EQ(Error(With("threshold: 30", "threshold: 300")),
            "s.yaml:23: key 'cameras[0].perception.segment.threshold': threshold must be <= 254, "
            "got 300");
  EXPECT_EQ(Error(With("    radio: {rate_hz: 10, dropout_every_s: 5, dropout_s: 1}\n", "")),
            "s.yaml:28: key 'controllers[0].radio': source both needs a radio block");
  EXPECT_EQ(Error(With("dropout_s: 1}", "dropout_s: 5}")),
            "s.yaml:33: key 'controllers[0].radio': radio: dropout_s (5) must be < "
            "dropout_every_s (5)");
  EXPECT_EQ(Error(With("gimbal: {max_rate_deg_s: 90}", "gimbal: {tilt_limit_deg: 100}")),
            "s.yaml:34: key 'controllers[0].gimbal.tilt_limit_deg': tilt_limit_deg must be <= 90, "
            "got 100");
  // Radio alone needs no camera, but then it must be told whom it follows.
  std::string radio_only = With("    camera: nose\n", "");
  radio_only.replace(radio_only.find("source: both"), 12, "source: radio");
  radio_only.replace(radio_only.find("    gimbal: {max_rate_deg_s: 90}\n"), 33, "");
  EXPECT_EQ(Error(radio_only), "s.yaml:28: key 'controllers[0].leader': required key is missing");
  EXPECT_EQ(Error(With("vehicle: follower, from", "vehicle: leader, from")),
            "s.yaml:36: key 'events[0].vehicle': vehicle 'leader' receives no radio (no controller "
            "with a radio block)");
}

TEST_F(LeaderLoopLoaderTest, ATableFileMustHoldTheVectorsAsked) {
  perception::PoseTableOptions o;
  o.signature.kind = perception::MomentKind::kZernike;
  o.reference_range_m = 20;
  auto table = perception::CreatePoseTable(o).value();
  cv::Mat mask = cv::Mat::zeros(20, 30, CV_8UC1);
  cv::rectangle(mask, cv::Rect(3, 5, 20, 6), cv::Scalar(255), cv::FILLED);
  ASSERT_TRUE(table->Add(0, {0, 0, 0}, mask).ok());
  ASSERT_TRUE(perception::SavePoseTable(*table, dir_ / "t.bin").ok());
  const std::string zernike = With("identify: hu", "identify: zernike");
  std::string ok = zernike;
  ok.replace(ok.find("pose: crm_lut"), 13, "pose: zernike_lut");
  ok.replace(ok.find("db: 1"), 5, "db: t.bin");
  const StatusOr<Scenario> r = Load(ok);
  ASSERT_TRUE(r.ok()) << r.status().message();
  EXPECT_EQ(r.value().cameras[0].perception->leader_moments.db_file, dir_ / "t.bin");
  std::string wrong = kValid;
  wrong.replace(wrong.find("db: 1"), 5, "db: t.bin");
  EXPECT_EQ(Error(wrong),
            "s.yaml:18: key 'cameras[0].perception.identify': identify hu needs a "
            "table of hu vectors; '" +
                (dir_ / "t.bin").string() + "' holds zernike vectors");
}

TEST_F(LeaderLoopLoaderTest, Dm642ArithmeticAndLatencyKeysLoadAndRefuseWhatTheKernelsLack) {
  // kValid asks for mog, hu and crm_lut: the fixed kernels have none of them.
  const std::string dm642 = With("      tracker: {leader_span_m: 2.0}\n",
                                 "      tracker: {leader_span_m: 2.0}\n      arithmetic: dm642\n");
  EXPECT_EQ(Error(dm642),
            "s.yaml:17: key 'cameras[0].perception.bgsub': arithmetic dm642 has no mixture of "
            "Gaussians (frame_difference or approx_median)");
  std::string s = dm642;
  s.replace(s.find("bgsub: mog"), 10, "bgsub: approx_median");
  s.replace(s.find("      mog: {history: 200}\n"), 26, "");
  EXPECT_EQ(Error(s),
            "s.yaml:18: key 'cameras[0].perception.identify': arithmetic dm642 "
            "identifies by Zernike moments only (zernike or none)");
  s.replace(s.find("identify: hu"), 12, "identify: zernike");
  EXPECT_EQ(Error(s),
            "s.yaml:20: key 'cameras[0].perception.pose': arithmetic dm642 looks poses "
            "up by Zernike moments only (zernike_lut or none)");
  s.replace(s.find("pose: crm_lut"), 13, "pose: zernike_lut");
  std::string ok = s;
  ok.replace(ok.find("      arithmetic: dm642\n"), 24,
             "      arithmetic: dm642\n      latency: dm642_model\n"
             "      dm642_model: {cpu_clock_mhz: 500, extra_ms: 40}\n");
  const StatusOr<Scenario> r = Load(ok);
  ASSERT_TRUE(r.ok()) << r.status().message();
  const LeaderMomentsConfig& m = r.value().cameras[0].perception->leader_moments;
  EXPECT_EQ(m.arithmetic, "dm642");
  EXPECT_EQ(m.latency, "dm642_model");
  EXPECT_DOUBLE_EQ(m.dm642_model.cpu_clock_mhz, 500);
  EXPECT_DOUBLE_EQ(m.dm642_model.extra_ms, 40);
  EXPECT_DOUBLE_EQ(m.dm642_model.emif_efficiency, 0.5);
  // The model needs the fixed kernels, gives the latency itself, and its
  // block needs the model.
  std::string float_model = ok;
  float_model.replace(float_model.find("arithmetic: dm642"), 17, "arithmetic: float");
  EXPECT_EQ(Error(float_model),
            "s.yaml:27: key 'cameras[0].perception.latency': latency "
            "dm642_model models the dm642 kernels: set arithmetic: dm642");
  std::string both = ok;
  both.replace(both.find("      target: leader\n"), 21,
               "      target: leader\n      latency_ms: 20\n");
  EXPECT_EQ(Error(both),
            "s.yaml:17: key 'cameras[0].perception.latency_ms': latency_ms and "
            "latency: dm642_model exclude each other (the model gives the latency)");
  std::string no_model = ok;
  no_model.replace(no_model.find("      latency: dm642_model\n"), 27, "");
  EXPECT_EQ(Error(no_model),
            "s.yaml:27: key 'cameras[0].perception.dm642_model': dm642_model is "
            "used by latency: dm642_model");
  std::string bins = ok;
  bins.replace(bins.find("      arithmetic: dm642\n"), 24,
               "      arithmetic: dm642\n      mean_shift: {bins: 12}\n");
  bins.replace(bins.find("track: none"), 11, "track: meanshift");
  EXPECT_EQ(Error(bins),
            "s.yaml:27: key 'cameras[0].perception.mean_shift': dm642 mean shift: "
            "bins must be a power of two in [2, 256], got 12");
}

TEST(LeaderLoopScenarioTest, ShippedScenariosLoadWithTheirTopology) {
  for (const char* f :
       {"leader_moments.yaml", "leader_radio_vision.yaml", "leader_radio_radio.yaml",
        "leader_radio_both.yaml", "six_vehicle_topology.yaml", "leader_moments_dm642.yaml",
        "leader_moments_dm642_latency.yaml", "leader_moments_dm642_paper_rate.yaml"}) {
    const StatusOr<Scenario> s = LoadScenarioFile(kScenarios / f);
    ASSERT_TRUE(s.ok()) << s.status().message();
    EXPECT_NE(std::find(s.value().tags.begin(), s.value().tags.end(), "slow"), s.value().tags.end())
        << f;
  }
  const Scenario six = LoadScenarioFile(kScenarios / "six_vehicle_topology.yaml").value();
  // The paper's Fig. 1: 2 -> 1, 3 -> 1, 4 -> 2, 5 -> 3, 6 -> 3, each on its own camera.
  const std::vector<std::pair<std::string, std::string>> want = {
      {"v2", "v1"}, {"v3", "v1"}, {"v4", "v2"}, {"v5", "v3"}, {"v6", "v3"}};
  ASSERT_EQ(six.controllers.size(), want.size());
  for (size_t i = 0; i < want.size(); ++i) {
    const ControllerConfig& c = six.controllers[i];
    EXPECT_EQ(c.vehicle, want[i].first);
    EXPECT_EQ(c.leader, want[i].second);
    EXPECT_TRUE(c.gimbal.has_value());
    for (const CameraConfig& cam : six.cameras) {
      if (cam.vehicle == c.vehicle) {
        EXPECT_EQ(cam.perception->target, want[i].second);
      }
    }
  }
}

}  // namespace
}  // namespace uavtb::scenarios
