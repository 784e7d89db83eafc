// Datagen (docs/datagen.md): the formats agree with each other and with the
// masks, the manifest catches tampering, shards merge into the unsharded
// dataset and a resumed run equals an uninterrupted one, byte for byte.
#include "uavtb/workflows/datagen.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <set>
#include <sstream>

#include "support/file_tree.h"

namespace uavtb::workflows {
namespace {

namespace fs = std::filesystem;
using Json = nlohmann::json;

using testing::ReadFile;
using testing::Tree;

void WriteFile(const fs::path& p, const std::string& text) {
  std::ofstream(p, std::ios::binary) << text;
}

// The first n comma-separated fields of a line.
std::string FirstFields(const std::string& line, int n) {
  size_t end = 0;
  for (int i = 0; i < n && end != std::string::npos; ++i) end = line.find(',', end + (i > 0));
  return line.substr(0, end);
}

// Every regular file under dir, relative path -> contents.

void ExpectSameTree(const fs::path& a, const fs::path& b) {
  const auto ta = Tree(a), tb = Tree(b);
  std::set<std::string> names;
  for (const auto& [k, v] : ta) names.insert(k);
  for (const auto& [k, v] : tb) names.insert(k);
  int differing = 0;
  for (const auto& n : names) {
    const bool same = ta.count(n) && tb.count(n) && ta.at(n) == tb.at(n);
    if (!same && ++differing <= 5) ADD_FAILURE() << n << " differs between " << a << " and " << b;
  }
  EXPECT_EQ(differing, 0);
}

// A 320 x 240 copy of the short scenario and a spec of 3 sequences x 6 frames
// with a drawn noise chain.
class DatagenTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = fs::temp_directory_path() / ("uavtb_datagen_test_" + std::to_string(::getpid()));
    fs::create_directories(dir_);
    std::string scenario =
        ReadFile(fs::path(UAVTB_SOURCE_DIR) / "scenarios/leader_follower_short.yaml");
    scenario.replace(scenario.find("width: 640"), 10, "width: 320");
    scenario.replace(scenario.find("height: 480"), 11, "height: 240");
    WriteFile(dir_ / "scenario.yaml", scenario);
    WriteFile(dir_ / "spec.yaml", R"(name: test_set
scenario: scenario.yaml
seed: 3
sequences: 3
frames_per_sequence: 6
frame_rate_hz: 5
warmup_s: 1
segmentation: rle
labels: {min_visible_fraction: 0.05, min_box_px: 2, difficult_box_px: 10}
randomize:
  airframe: {vehicle: leader, classes: [quad_x_450, cessna_like], size_m: [1.0, 1.6]}
  livery: {vehicle: leader, min: [0.2, 0.2, 0.2], max: [1, 1, 1]}
  offset: {x: [-14, -8], y: [-2, 2], z: [-1, 1]}
  camera: {pitch_deg: [-2, 4]}
  environment: {time_of_day_h: [9, 15], ambient: [0.9, 1.1], ground: [ground, meadow, gravel]}
  injectors:
    - {type: lens_distortion, k1: {uniform: [-0.2, -0.1]}}
    - {type: gaussian_noise, variance: {uniform: [0.001, 0.003]}, probability: 0.7}
)");
    auto spec = LoadDatagenSpec(dir_ / "spec.yaml");
    ASSERT_TRUE(spec.ok()) << spec.status().message();
    spec_ = new DatagenSpec(spec.value());
    DatagenOptions opt;
    opt.out_dir = dir_ / "full";
    auto r = RunDatagen(*spec_, opt);
    ASSERT_TRUE(r.ok()) << r.status().message();
    ASSERT_TRUE(r->finalized);
    ASSERT_EQ(r->frames, 18);
  }
  static void TearDownTestSuite() {
    delete spec_;
    std::error_code ec;
    fs::remove_all(dir_, ec);
  }

  static fs::path dir_;
  static DatagenSpec* spec_;
};
fs::path DatagenTest::dir_;
DatagenSpec* DatagenTest::spec_ = nullptr;

TEST_F(DatagenTest, CocoPassesAStrictSchemaCheck) {
  const Json coco = Json::parse(ReadFile(dir_ / "full/annotations/coco.json"));
  std::set<long> category_ids, image_ids, annotation_ids;
  for (const auto& c : coco.at("categories"))
    EXPECT_TRUE(category_ids.insert(c.at("id").get<long>()).second);
  // The categories are the spec's airframe classes, sorted, whatever was drawn.
  ASSERT_EQ(coco.at("categories").size(), 2u);
  EXPECT_EQ(coco["categories"][0]["name"], "cessna_like");
  EXPECT_EQ(coco["categories"][1]["name"], "quad_x_450");
  std::map<long, std::pair<int, int>> sizes;
  for (const auto& im : coco.at("images")) {
    EXPECT_TRUE(image_ids.insert(im.at("id").get<long>()).second);
    sizes[im.at("id").get<long>()] = {im.at("width").get<int>(), im.at("height").get<int>()};
    EXPECT_TRUE(fs::is_regular_file(dir_ / "full" / im.at("file_name").get<std::string>()));
  }
  ASSERT_EQ(image_ids.size(), 18u);
  ASSERT_GE(coco.at("annotations").size(), 15u) << "the leader should be in nearly every frame";
  for (const auto& a : coco.at("annotations")) {
    EXPECT_TRUE(annotation_ids.insert(a.at("id").get<long>()).second);
    ASSERT_TRUE(image_ids.count(a.at("image_id").get<long>()));
    EXPECT_TRUE(category_ids.count(a.at("category_id").get<long>()));
    const auto [w, h] = sizes[a.at("image_id").get<long>()];
    const auto& b = a.at("bbox");
    EXPECT_GE(b[0].get<double>(), 0);
    EXPECT_GE(b[1].get<double>(), 0);
    EXPECT_GT(b[2].get<double>(), 0);
    EXPECT_GT(b[3].get<double>(), 0);
    EXPECT_LE(b[0].get<double>() + b[2].get<double>(), w);
    EXPECT_LE(b[1].get<double>() + b[3].get<double>(), h);
    EXPECT_GT(a.at("area").get<double>(), 0);
    EXPECT_LE(a.at("area").get<double>(), b[2].get<double>() * b[3].get<double>());
    EXPECT_EQ(a.at("iscrowd"), 0);
    // The category is the airframe drawn for the annotation's sequence.
    const long k = (a.at("image_id").get<long>() - 1) / 6;
    const Json rec =
        Json::parse(ReadFile(dir_ / "full/sequences" / ("seq_000" + std::to_string(k) + ".json")));
    const std::string drawn = rec["drawn"]["airframe"];
    EXPECT_EQ(a.at("category_id").get<int>(), drawn == "cessna_like" ? 1 : 2);
    // The RLE covers the image and its ones count the area.
    const auto& rle = a.at("segmentation");
    long total = 0, ones = 0;
    for (size_t i = 0; i < rle.at("counts").size(); ++i) {
      total += rle["counts"][i].get<long>();
      if (i % 2) ones += rle["counts"][i].get<long>();
    }
    EXPECT_EQ(total, static_cast<long>(w) * h);
    EXPECT_EQ(ones, a.at("area").get<long>());
  }
}

TEST_F(DatagenTest, YoloMotPoseAndMasksAgreeWithCoco) {
  const fs::path d = dir_ / "full";
  const Json coco = Json::parse(ReadFile(d / "annotations/coco.json"));
  std::map<long, Json> images;
  for (const auto& im : coco["images"]) images[im["id"].get<long>()] = im;
  std::map<std::string, std::vector<std::string>> mot_lines;
  for (const auto& a : coco["annotations"]) {
    const Json& im = images[a["image_id"].get<long>()];
    const std::string file = im["file_name"];
    const std::string stem =
        fs::path(file).parent_path().filename().string() + "/" + fs::path(file).stem().string();
    const double w = im["width"], h = im["height"];
    const auto& b = a["bbox"];
    // YOLO: one line per annotation of the image, normalised centre and size.
    std::istringstream yolo(ReadFile(d / "labels" / (stem + ".txt")));
    int cls = -1;
    double cx = 0, cy = 0, bw = 0, bh = 0;
    ASSERT_TRUE(yolo >> cls >> cx >> cy >> bw >> bh) << stem;
    EXPECT_EQ(cls, a["category_id"].get<int>() - 1);
    EXPECT_NEAR(cx * w, b[0].get<double>() + b[2].get<double>() / 2, 1e-3);
    EXPECT_NEAR(cy * h, b[1].get<double>() + b[3].get<double>() / 2, 1e-3);
    EXPECT_NEAR(bw * w, b[2].get<double>(), 1e-3);
    EXPECT_NEAR(bh * h, b[3].get<double>(), 1e-3);
    // MOT: 1-based frame and pixel coordinates.
    char line[160];
    std::snprintf(line, sizeof line, "%d,%d,%d,%d,%d,%d", im["frame_index"].get<int>() + 1,
                  a["track_id"].get<int>(), b[0].get<int>() + 1, b[1].get<int>() + 1,
                  b[2].get<int>(), b[3].get<int>());
    mot_lines[im["sequence"].get<std::string>()].push_back(line);
    // The mask holds the track id on exactly `area` pixels, all inside the box.
    const cv::Mat mask =
        cv::imread((d / im["mask_file"].get<std::string>()).string(), cv::IMREAD_UNCHANGED);
    ASSERT_EQ(mask.type(), CV_16UC1);
    const cv::Mat mine = mask == a["track_id"].get<int>();
    EXPECT_EQ(cv::countNonZero(mine), a["area"].get<int>());
    const cv::Rect box(b[0], b[1], b[2], b[3]);
    EXPECT_EQ(cv::countNonZero(mine(box)), a["area"].get<int>());
    // Depth: millimetres, the object's pixels near its range.
    const cv::Mat depth =
        cv::imread((d / im["depth_file"].get<std::string>()).string(), cv::IMREAD_UNCHANGED);
    ASSERT_EQ(depth.type(), CV_16UC1);
    const double z_mm = cv::mean(depth, mine)[0];
    EXPECT_NEAR(z_mm / 1000.0, a["p_cam_m"][2].get<double>(), 1.0);
    // Pose: the same relative pose.
    const Json pose = Json::parse(ReadFile(d / "pose" / (stem + ".json")));
    ASSERT_EQ(pose["objects"].size(), 1u);
    EXPECT_EQ(pose["objects"][0]["p_cam_m"], a["p_cam_m"]);
    EXPECT_EQ(pose["objects"][0]["ypr_deg"], a["ypr_deg"]);
  }
  for (const auto& [seq, expected] : mot_lines) {
    std::istringstream gt(ReadFile(d / "mot" / seq / "gt/gt.txt"));
    std::vector<std::string> got;
    for (std::string l; std::getline(gt, l);) got.push_back(FirstFields(l, 6));
    EXPECT_EQ(got, expected) << seq;
  }
}

TEST_F(DatagenTest, ManifestVerifiesAndCatchesTampering) {
  auto ok = VerifyDataset(dir_ / "full");
  ASSERT_TRUE(ok.ok()) << ok.status().message();
  EXPECT_TRUE(ok->problems.empty());
  EXPECT_GT(ok->files, 18 * 5);
  const fs::path copy = dir_ / "tampered";
  fs::copy(dir_ / "full", copy, fs::copy_options::recursive);
  std::string label = ReadFile(copy / "labels/seq_0001/000002.txt");
  label[2] = label[2] == '1' ? '2' : '1';
  WriteFile(copy / "labels/seq_0001/000002.txt", label);
  WriteFile(copy / "images/seq_0000/extra.png", "x");
  fs::remove(copy / "pose/seq_0002/000005.json");
  auto bad = VerifyDataset(copy);
  ASSERT_TRUE(bad.ok());
  ASSERT_EQ(bad->problems.size(), 3u);
  EXPECT_NE(bad->problems[0].find("images/seq_0000/extra.png: not in the manifest"),
            std::string::npos);
  EXPECT_NE(bad->problems[1].find("labels/seq_0001/000002.txt: checksum"), std::string::npos);
  EXPECT_NE(bad->problems[2].find("pose/seq_0002/000005.json: missing"), std::string::npos);
}

TEST_F(DatagenTest, ShardsMergeIntoTheUnshardedDataset) {
  std::vector<fs::path> shards;
  for (int i : {1, 0}) {  // order given to merge does not matter
    DatagenOptions opt;
    opt.out_dir = dir_ / ("shard" + std::to_string(i));
    opt.shard = {i, 2};
    auto r = RunDatagen(*spec_, opt);
    ASSERT_TRUE(r.ok()) << r.status().message();
    EXPECT_FALSE(r->finalized);
    EXPECT_EQ(r->sequences_done, i == 0 ? 2 : 1);
    shards.push_back(opt.out_dir);
  }
  ASSERT_TRUE(MergeDatagen(shards, dir_ / "merged").ok());
  ExpectSameTree(dir_ / "full", dir_ / "merged");
  // A missing shard, a shard given twice, a foreign shard: refused.
  Status missing = MergeDatagen({shards[0]}, dir_ / "m2");
  EXPECT_NE(missing.message().find("shard 0/2 is missing"), std::string::npos) << missing.message();
  Status twice = MergeDatagen({shards[0], shards[0], shards[1]}, dir_ / "m3");
  EXPECT_NE(twice.message().find("given twice"), std::string::npos) << twice.message();
  Status not_shard = MergeDatagen({dir_ / "full"}, dir_ / "m4");
  EXPECT_NE(not_shard.message().find("no shard.json"), std::string::npos) << not_shard.message();
}

TEST_F(DatagenTest, ResumeAfterAnInterruptionEqualsAnUninterruptedRun) {
  const fs::path d = dir_ / "resumed";
  fs::copy(dir_ / "full", d, fs::copy_options::recursive);
  // What a kill leaves: no dataset-level files, sequence 1 unfinished (no
  // record, some frames missing), a half-written temporary file.
  for (const char* f : {"dataset.json", "annotations/coco.json", "sequences/seq_0001.json",
                        "images/seq_0001/000004.png", "pose/seq_0001/000005.json"}) {
    fs::remove(d / f);
  }
  fs::remove_all(d / "mot");
  WriteFile(d / "images/seq_0001/000004.png.tmp-12345", "half");
  // A record whose file lost bytes is redone too.
  WriteFile(d / "pose/seq_0002/000000.json", "{}");
  DatagenOptions opt;
  opt.out_dir = d;
  auto r = RunDatagen(*spec_, opt);
  ASSERT_TRUE(r.ok()) << r.status().message();
  EXPECT_EQ(r->sequences_skipped, 1);
  EXPECT_EQ(r->sequences_done, 2);
  ExpectSameTree(dir_ / "full", d);
  // Complete: a further run does nothing; a different seed is refused.
  auto again = RunDatagen(*spec_, opt);
  ASSERT_TRUE(again.ok());
  EXPECT_EQ(again->sequences_done + again->sequences_skipped, 0);
  opt.seed = 99;
  auto other = RunDatagen(*spec_, opt);
  ASSERT_FALSE(other.ok());
  EXPECT_NE(other.status().message().find("holds another dataset"), std::string::npos);
}

TEST_F(DatagenTest, EnvironmentIsDrawnPerSequenceWithinItsRanges) {
  std::set<double> hours;
  for (int k = 0; k < 3; ++k) {
    const Json rec =
        Json::parse(ReadFile(dir_ / "full/sequences" / ("seq_000" + std::to_string(k) + ".json")));
    const Json& e = rec.at("drawn").at("environment");
    const double hour = e.at("time_of_day_h").get<double>();
    EXPECT_GE(hour, 9);
    EXPECT_LE(hour, 15);
    hours.insert(hour);
    EXPECT_GE(e.at("ambient").get<double>(), 0.9);
    EXPECT_LE(e.at("ambient").get<double>(), 1.1);
    const std::string ground = e.at("ground");
    EXPECT_TRUE(ground == "ground" || ground == "meadow" || ground == "gravel") << ground;
  }
  EXPECT_EQ(hours.size(), 3u) << "every sequence draws its own time of day";
}

TEST_F(DatagenTest, SpecErrorsNameFileLineAndKey) {
  const std::string base = "scenario: scenario.yaml\n";
  auto error_of = [&](const std::string& body) {
    WriteFile(dir_ / "bad.yaml", base + body);
    auto s = LoadDatagenSpec(dir_ / "bad.yaml");
    return s.ok() ? std::string("loaded") : s.status().message();
  };
  EXPECT_NE(error_of("frames_per_sequnce: 5\n").find("did you mean 'frames_per_sequence'"),
            std::string::npos);
  EXPECT_NE(error_of("camera: follower/nsoe\n").find("bad.yaml:2: key 'camera'"),
            std::string::npos);
  const std::string range = error_of(
      "randomize:\n  injectors:\n    - {type: gaussian_noise, variance: {uniform: [-0.1, "
      "0.01]}}\n");
  EXPECT_NE(range.find("bad.yaml:4"), std::string::npos) << range;
  EXPECT_NE(range.find("variance"), std::string::npos) << range;
  EXPECT_NE(error_of("randomize:\n  injectors:\n    - {type: jpeg, quality: {integer: [90, 40]}}\n")
                .find("low <= high"),
            std::string::npos);
  EXPECT_NE(error_of("randomize:\n  speed: [3]\n").find("a range is [low, high]"),
            std::string::npos);
  EXPECT_NE(error_of("randomize:\n  airframe: {vehicle: leader, classes: [cesna_like]}\n")
                .find("did you mean 'cessna_like'"),
            std::string::npos);
  EXPECT_NE(error_of("randomize:\n  airframe: {vehicle: follower, classes: all}\n")
                .find("cannot wear an airframe"),
            std::string::npos);
  EXPECT_NE(error_of("randomize:\n  worlds: [no_such_world.xml]\n").find("not found"),
            std::string::npos);
  EXPECT_EQ(error_of("randomize:\n  environment: {ground: [meadow, lava]}\n"),
            (dir_ / "bad.yaml").string() +
                ":3: key 'randomize.environment.ground': the world has no material 'lava' (world "
                "open_field.xml)");
  EXPECT_NE(error_of("randomize:\n  environment: {time_of_day_h: [5, 12]}\n")
                .find(":3: key 'randomize.environment.time_of_day_h': the sun is "),
            std::string::npos);
  EXPECT_NE(
      error_of("randomize:\n  environment: {time_of_day_h: [8, 12], sun_azimuth_deg: [0, 90]}\n")
          .find("not both"),
      std::string::npos);
  EXPECT_FALSE(ParseShard("2/2").ok());
  EXPECT_FALSE(ParseShard("1-2").ok());
  ASSERT_TRUE(ParseShard("1/3").ok());
  EXPECT_EQ(ParseShard("1/3")->count, 3);
}

}  // namespace
}  // namespace uavtb::workflows
