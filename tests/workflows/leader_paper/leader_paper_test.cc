// leader-db and eval-leader (scenarios/leader_db.h) on a reduced grid: small
// images, a coarse pose grid, four Database-3 classes. The databases are
// complete and reproducible, an undistorted database image finds its own
// entry, mild distortions keep identification right, and the tables and
// charts are written and well formed, the same for any number of processes.
#include "uavtb/workflows/leader_paper.h"

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <sstream>

#include "support/file_tree.h"
#include "uavtb/perception/identify/feature_identifier.h"
#include "uavtb/perception/identify/moment_identifier.h"
#include "uavtb/perception/moments/moments.h"
#include "uavtb/render/inject/motion_blur.h"
#include "uavtb/render/inject/noise.h"
#include "uavtb/sim/world.h"

namespace uavtb::workflows {
namespace {

namespace fs = std::filesystem;
using Json = nlohmann::json;

using testing::ReadFile;
using testing::Tree;

Json ReadJson(const fs::path& p) { return Json::parse(ReadFile(p)); }

LeaderDbOptions SmallOptions(const fs::path& out) {
  LeaderDbOptions o;
  o.out_dir = out;
  o.scene.width = 200;
  o.scene.height = 150;
  o.db1_grid = {0, 20, 3};  // 27 views
  o.db2_grid = {0, 30, 2};  // 8 views
  o.db3_classes = {"quad_x_450", "cessna_like", "heli_scout_3blade", "airliner_twin"};
  return o;
}

class LeaderDbTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new fs::path(fs::temp_directory_path() /
                        ("uavtb_leader_db_test_" + std::to_string(::getpid())));
    fs::remove_all(*dir_);
    auto r = WriteLeaderDatabases(SmallOptions(*dir_ / "db"));
    ASSERT_TRUE(r.ok()) << r.status().message();
    EXPECT_EQ(r->images, 27 + 8 + 20);
  }
  static void TearDownTestSuite() {
    fs::remove_all(*dir_);
    delete dir_;
  }
  void SetUp() override {
    ASSERT_TRUE(fs::exists(*dir_ / "db" / "leader_db.json"));
    warnings_ = sim::MujocoWarningCount();
  }
  void TearDown() override { EXPECT_EQ(sim::MujocoWarningCount(), warnings_); }

  static fs::path Db(int k) { return *dir_ / "db" / ("db" + std::to_string(k)); }

  static fs::path* dir_;
  int warnings_ = 0;
};
fs::path* LeaderDbTest::dir_ = nullptr;

TEST_F(LeaderDbTest, DatabasesHoldImagesMasksLabelsAndTables) {
  const Json index = ReadJson(*dir_ / "db" / "leader_db.json");
  ASSERT_EQ(index["databases"].size(), 3u);
  const int counts[] = {27, 8, 20};
  for (int k = 1; k <= 3; ++k) {
    const Json labels = ReadJson(Db(k) / "labels.json");
    EXPECT_EQ(labels["database"], k);
    EXPECT_EQ(labels["scene"]["width"], 200);
    ASSERT_EQ(labels["views"].size(), static_cast<size_t>(counts[k - 1]));
    for (const Json& v : labels["views"]) {
      const cv::Mat image = cv::imread((Db(k) / v["image"].get<std::string>()).string());
      const cv::Mat mask =
          cv::imread((Db(k) / v["mask"].get<std::string>()).string(), cv::IMREAD_GRAYSCALE);
      ASSERT_EQ(image.size(), cv::Size(200, 150));
      ASSERT_EQ(mask.size(), image.size());
      EXPECT_EQ(cv::countNonZero(mask), v["object_px"].get<int>());
      EXPECT_EQ(cv::countNonZero(mask == 255) + cv::countNonZero(mask == 0), 200 * 150);
      const cv::Rect box = cv::boundingRect(mask);
      EXPECT_EQ(box, cv::Rect(v["box"][0], v["box"][1], v["box"][2], v["box"][3]));
      // The table entry's mask is the binarised image; it agrees with the
      // segmentation up to the anti-aliased fringe.
      EXPECT_EQ(cv::countNonZero(perception::ForegroundMask(image)), v["m00"].get<double>());
      EXPECT_GT(v["mask_iou"].get<double>(), 0.85) << v["image"];
    }
    for (const char* table : {"hu.plt", "crm.plt", "zernike.plt"}) {
      auto t = perception::LoadPoseTable(Db(k) / table);
      ASSERT_TRUE(t.ok()) << t.status().message();
      EXPECT_EQ(t.value()->entries().size(), labels["views"].size());
      EXPECT_DOUBLE_EQ(t.value()->options().reference_range_m, 2.5);
    }
  }
  // Database-1's views are the grid, pitch slowest, roll fastest.
  const Json db1 = ReadJson(Db(1) / "labels.json");
  EXPECT_EQ(db1["views"][1]["roll_deg"], 20.0);
  EXPECT_EQ(db1["views"][3]["yaw_deg"], 20.0);
  EXPECT_EQ(db1["views"][9]["pitch_deg"], 20.0);
  EXPECT_EQ(ReadJson(Db(3) / "labels.json")["classes"].size(), 4u);
}

// Seen from straight behind, a roll turns the leader about the line of
// sight: the tilt of the binarised render's principal axis follows the roll
// (counter-clockwise positive in the image, so lowering the right wing,
// which is on the image's right, turns it clockwise: minus the roll).
TEST_F(LeaderDbTest, TiltOfARenderedLeaderFollowsItsRollWithinOneDegree) {
  LeaderDbOptions o = SmallOptions(*dir_ / "rolled");
  o.databases = {3};
  o.scene.width = 400;
  o.scene.height = 300;
  o.scene.azimuth_deg = 180;
  o.scene.elevation_deg = 0;
  o.db3_classes = {"cessna_like", "airliner_twin"};
  const std::vector<double> rolls = {0, 25, -15, 40};
  o.db3_views.clear();
  for (double roll : rolls) o.db3_views.push_back({0, 0, roll});
  ASSERT_TRUE(WriteLeaderDatabases(o).ok());
  const Json labels = ReadJson(*dir_ / "rolled" / "db3" / "labels.json");
  std::map<std::string, double> level;  // per class, the tilt at roll 0
  for (const Json& v : labels["views"]) {
    const cv::Mat image =
        cv::imread((*dir_ / "rolled" / "db3" / v["image"].get<std::string>()).string());
    const double tilt_deg = perception::PrincipalAxisAngleRad(
                                perception::ComputeMoments(perception::ForegroundMask(image))) *
                            180 / CV_PI;
    const std::string cls = v["class"];
    const double roll = v["roll_deg"];
    if (roll == 0) {
      level[cls] = tilt_deg;
      EXPECT_NEAR(tilt_deg, 0, 1) << cls << ": wings level, a horizontal major axis";
    } else {
      ASSERT_TRUE(level.count(cls));
      EXPECT_NEAR(tilt_deg - level[cls], -roll, 1) << cls << " rolled " << roll;
    }
  }
  EXPECT_EQ(level.size(), 2u);
}

TEST_F(LeaderDbTest, TheSameOptionsWriteTheSameBytes) {
  LeaderDbOptions o = SmallOptions(*dir_ / "again");
  o.databases = {2};
  ASSERT_TRUE(WriteLeaderDatabases(o).ok());
  EXPECT_EQ(Tree(*dir_ / "again" / "db2"), Tree(Db(2)));
}

TEST_F(LeaderDbTest, AnUndistortedDatabaseImageReturnsItsOwnEntry) {
  for (int k : {1, 2}) {
    const Json labels = ReadJson(Db(k) / "labels.json");
    for (const char* file : {"hu.plt", "crm.plt", "zernike.plt"}) {
      auto table = perception::LoadPoseTable(Db(k) / file);
      ASSERT_TRUE(table.ok());
      for (size_t i = 0; i < labels["views"].size(); ++i) {
        const cv::Mat image =
            cv::imread((Db(k) / labels["views"][i]["image"].get<std::string>()).string());
        const perception::PoseEstimate e =
            table.value()->Lookup(perception::ForegroundMask(image), 0);
        ASSERT_TRUE(e.found);
        EXPECT_EQ(e.entry, i) << file << " " << labels["views"][i]["image"];
        EXPECT_EQ(e.distance, 0.0);
        EXPECT_NEAR(e.scale, 1.0, 1e-12);
        EXPECT_NEAR(e.range_m, 2.5, 1e-9);
      }
    }
  }
  // Database-3's table is the identification database: Lookup over every
  // object names the class.
  const Json labels = ReadJson(Db(3) / "labels.json");
  auto ident = perception::LoadPoseTable(Db(3) / "zernike.plt");
  ASSERT_TRUE(ident.ok());
  for (const Json& v : labels["views"]) {
    const cv::Mat image = cv::imread((Db(3) / v["image"].get<std::string>()).string());
    EXPECT_EQ(ident.value()
                  ->Lookup(perception::ForegroundMask(image), perception::kAnyObject)
                  .object_index,
              v["object"].get<int>());
  }
}

// Mild settings of every test but occlusion, through the injectors, then
// binarised (or cut out for SIFT) and identified against Database-3.
TEST_F(LeaderDbTest, MildDistortionsKeepZernikeAndSiftIdentificationRight) {
  const Json labels = ReadJson(Db(3) / "labels.json");
  perception::MomentIdentifierOptions mo;
  auto zm = perception::CreateMomentIdentifier(mo);
  auto sift = perception::CreateFeatureIdentifier({});
  ASSERT_TRUE(zm.ok() && sift.ok());
  std::vector<cv::Mat> images;
  for (const Json& v : labels["views"]) {
    images.push_back(cv::imread((Db(3) / v["image"].get<std::string>()).string()));
    const cv::Mat fg = perception::ForegroundMask(images.back());
    ASSERT_TRUE(zm.value()->Add(v["object"].get<int>(), v["view"].get<int>(), fg).ok());
    ASSERT_TRUE(
        sift.value()->Add(v["object"].get<int>(), perception::FeatureView(images.back(), fg)).ok());
  }
  int zm_right = 0, sift_right = 0, n = 0;
  for (size_t i = 0; i < images.size(); ++i) {
    const int truth = labels["views"][i]["object"].get<int>();
    std::vector<cv::Mat> distorted(5);
    cv::resize(images[i], distorted[0], cv::Size(), 0.9, 0.9, cv::INTER_AREA);
    const std::unique_ptr<render::Injector> injectors[] = {
        render::CreateGaussianNoise({0, 0.01}), render::CreatePoissonNoise({}),
        render::CreateSpeckleNoise({0.01}), render::CreateMotionBlur({3, 11})};
    for (int k = 0; k < 4; ++k) {
      render::Frame f;
      f.image = images[i].clone();
      Rng rng(7, "inject.test", std::to_string(i * 4 + k));
      render::InjectContext ctx{rng};
      injectors[k]->Apply(f, ctx);
      distorted[k + 1] = f.image;
    }
    for (const cv::Mat& d : distorted) {
      const cv::Mat fg = perception::ForegroundMask(d);
      zm_right += zm.value()->Identify(fg).object_index == truth;
      sift_right += sift.value()->Identify(perception::FeatureView(d, fg)).object_index == truth;
      ++n;
    }
  }
  EXPECT_GE(zm_right, 0.95 * n) << zm_right << " of " << n;
  EXPECT_GE(sift_right, 0.9 * n) << sift_right << " of " << n;
}

TEST_F(LeaderDbTest, EvalWritesTheTablesAndChartsTheSameForAnyJobs) {
  LeaderEvalOptions o;
  o.data_dir = *dir_ / "db";
  o.out_dir = *dir_ / "eval1";
  o.db = 1;
  o.images = 8;
  o.asift_images = 1;
  auto r = RunLeaderEval(o);
  ASSERT_TRUE(r.ok()) << r.status().message();
  EXPECT_EQ(r->queries, 2 * 6 * 8);
  ASSERT_EQ(r->identification.size(), 6u);  // HM, CRM, ZM, SIFT, ASIFT, ZM + SIFT
  ASSERT_EQ(r->pose.size(), 4u);            // HM, CRM, ZM, ZM + visible part
  EXPECT_EQ(r->identification[5].method, "ZM + SIFT");
  EXPECT_EQ(r->pose[3].method, "ZM + visible part");
  const fs::path out = o.out_dir;
  for (const char* f : {"table2_identification", "table3_pose_db1"}) {
    const cv::Mat chart = cv::imread((out / (std::string(f) + ".png")).string());
    EXPECT_EQ(chart.size(), cv::Size(1100, 560)) << f;
    std::istringstream csv(ReadFile(out / (std::string(f) + ".csv")));
    std::string line;
    std::getline(csv, line);
    EXPECT_EQ(line, "method,source,scale,gaussian,poisson,speckle,blur,occlusion,scale_0.7-1.2");
    int rows = 0;
    while (std::getline(csv, line)) {
      EXPECT_EQ(std::count(line.begin(), line.end(), ','), 8) << line;
      ++rows;
    }
    EXPECT_EQ(rows, 12) << f;  // ours + paper per method (+ pose's +-1 step)
    const std::string md = ReadFile(out / (std::string(f) + ".md"));
    EXPECT_NE(md.find("| method | | scale | Gaussian | Poisson |"), std::string::npos);
  }
  const std::string t2 = ReadFile(out / "table2_identification.csv");
  EXPECT_NE(t2.find("ZM,paper,99,100,100,97,100,57.5,n/a"), std::string::npos);
  EXPECT_NE(t2.find("SIFT,paper,100,100,100,100,100,100,n/a"), std::string::npos);
  EXPECT_NE(t2.find("HM,paper,n/a,n/a,n/a,n/a,n/a,n/a,n/a"), std::string::npos);
  EXPECT_NE(t2.find("ZM + SIFT,paper,n/a,n/a,n/a,n/a,n/a,n/a,n/a"), std::string::npos);
  // Poisson noise leaves a black background black: every moment method
  // still finds the class and the exact pose.
  for (int m = 0; m < 3; ++m) {
    EXPECT_EQ(r->identification[m].percent[2], 100.0) << r->identification[m].method;
    EXPECT_EQ(r->pose[m].percent[2], 100.0) << r->pose[m].method;
  }
  const Json eval = ReadJson(out / "eval.json");
  EXPECT_DOUBLE_EQ(eval["pose"]["ZM"]["poisson"].get<double>(), r->pose[2].percent[2]);
  EXPECT_EQ(eval["asift_images_per_test"], 1);

  o.out_dir = *dir_ / "eval2";
  o.jobs = 2;
  ASSERT_TRUE(RunLeaderEval(o).ok());
  EXPECT_EQ(Tree(*dir_ / "eval1"), Tree(*dir_ / "eval2"));
}

TEST_F(LeaderDbTest, ZernikePoseOnTheDm642KernelsStaysWithinTwoPointsOfFloat) {
  LeaderEvalOptions o;
  o.data_dir = *dir_ / "db";
  o.out_dir = *dir_ / "eval_dm642";
  o.db = 1;
  o.images = 40;
  o.identification = false;
  o.dm642 = true;
  auto r = RunLeaderEval(o);
  ASSERT_TRUE(r.ok()) << r.status().message();
  ASSERT_EQ(r->pose.size(), 5u);
  EXPECT_EQ(r->pose[3].method, "ZM (DM642)");
  // Over all 240 queries (each test's share weighted alike).
  double zm = 0, fixed = 0;
  for (int t = 0; t < 6; ++t) {
    zm += r->pose[2].percent[t] / 6;
    fixed += r->pose[3].percent[t] / 6;
  }
  EXPECT_NEAR(fixed, zm, 2.0);
  EXPECT_GT(zm, 30.0);  // the tests are not all failures: the comparison means something
  const std::string csv = ReadFile(o.out_dir / "table3_pose_db1.csv");
  EXPECT_NE(csv.find("ZM (DM642),ours,"), std::string::npos);
  EXPECT_NE(csv.find("ZM (DM642) +-1 step,ours,"), std::string::npos);
  std::istringstream queries(ReadFile(o.out_dir / "queries_pose_db1.csv"));
  std::string header;
  std::getline(queries, header);
  EXPECT_EQ(header,
            "test,query,image,pitch_deg,yaw_deg,roll_deg,level,HM,CRM,ZM,ZM_DM642,HM_step,"
            "CRM_step,ZM_step,ZM_DM642_step,ZM_scale,fused,fused_step,part_iou,part_side,ZM_iou");
  std::printf("ZM %.2f %%, ZM (DM642) %.2f %% (mean over the six tests)\n", zm, fixed);
  // The fused pose keeps ZM's answer where ZM's entry overlaps the mask best,
  // so it is never below ZM by more than a query or two, and under occlusion,
  // where whole-silhouette moments fail, the visible part still finds it.
  const LeaderAccuracyRow& fused = r->pose[4];
  EXPECT_EQ(fused.method, "ZM + visible part");
  for (int t = 0; t < 6; ++t) {
    std::printf("%s: ZM %.1f %%, fused %.1f %%\n", LeaderTestNames()[t].c_str(),
                r->pose[2].percent[t], fused.percent[t]);
    EXPECT_GE(fused.percent[t], r->pose[2].percent[t] - 5.0) << LeaderTestNames()[t];
  }
  EXPECT_GE(fused.percent[5], 80.0);
  EXPECT_GE(fused.percent[5], r->pose[2].percent[5] + 40.0);
}

TEST_F(LeaderDbTest, BadOptionsAreOneClearError) {
  LeaderDbOptions o = SmallOptions(*dir_ / "bad");
  o.leader_class = "nope";
  EXPECT_NE(WriteLeaderDatabases(o).status().message().find("--leader: 'nope'"), std::string::npos);
  o = SmallOptions(*dir_ / "bad");
  o.databases = {2, 4};
  EXPECT_FALSE(WriteLeaderDatabases(o).ok());
  o = SmallOptions(*dir_ / "bad");
  o.databases = {2};
  o.scene.range_m = 0.4;  // the airframe overflows the image
  const Status st = WriteLeaderDatabases(o).status();
  EXPECT_FALSE(st.internal());
  EXPECT_NE(st.message().find("increase --range"), std::string::npos) << st.message();

  LeaderEvalOptions e;
  e.data_dir = *dir_ / "missing";
  e.out_dir = *dir_ / "eval_missing";
  const Status missing = RunLeaderEval(e).status();
  EXPECT_FALSE(missing.ok());
  EXPECT_FALSE(missing.internal());
  EXPECT_NE(missing.message().find("uavtb leader-db"), std::string::npos);
  e.data_dir = *dir_ / "db";
  e.db = 3;
  EXPECT_NE(RunLeaderEval(e).status().message().find("--db must be 1 or 2"), std::string::npos);
}

// The command line: bad arguments exit 2 with one line on stderr.
TEST_F(LeaderDbTest, CommandLineRejectsBadArgumentsWithExitTwo) {
  const std::string err = (*dir_ / "stderr.txt").string();
  const std::string cli = UAVTB_CLI;
  const auto run = [&](const std::string& args) {
    const int status = std::system((cli + " " + args + " 2>" + err + " >/dev/null").c_str());
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  };
  EXPECT_EQ(run("leader-db --out " + (*dir_ / "x").string() + " --leader nope"), 2);
  std::string text = ReadFile(err);
  EXPECT_EQ(std::count(text.begin(), text.end(), '\n'), 1) << text;
  EXPECT_NE(text.find("--leader"), std::string::npos);
  EXPECT_EQ(run("leader-db --out " + (*dir_ / "x").string() + " --databases 5"), 2);
  EXPECT_EQ(run("eval-leader --data " + (*dir_ / "missing").string()), 2);
  text = ReadFile(err);
  EXPECT_EQ(std::count(text.begin(), text.end(), '\n'), 1) << text;
  EXPECT_EQ(run("eval-leader --data " + (*dir_ / "db").string() + " --db 3"), 2);
  EXPECT_EQ(run("eval-leader --data " + (*dir_ / "db").string() + " --out " +
                (*dir_ / "x").string() + " --range-prior 0"),
            2);
  text = ReadFile(err);
  EXPECT_EQ(std::count(text.begin(), text.end(), '\n'), 1) << text;
  EXPECT_NE(text.find("--range-prior"), std::string::npos) << text;
  EXPECT_FALSE(fs::exists(*dir_ / "x"));
}

}  // namespace
}  // namespace uavtb::workflows
