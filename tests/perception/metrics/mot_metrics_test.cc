#include "uavtb/perception/metrics/mot_metrics.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>

#include "uavtb/core/rng.h"
#include "uavtb/perception/metrics/assignment.h"

namespace uavtb::perception {
namespace {

using detail::Assignment;
using detail::CostMatrix;
using detail::kForbidden;
using detail::SolveAssignment;

// ------------------------------------------------------------ assignment

struct BruteForce {
  int size = -1;
  double cost = 0;
};

// Every partial matching: the largest, then the cheapest.
BruteForce SolveByEnumeration(const CostMatrix& m) {
  BruteForce best;
  std::vector<char> used(m.cols(), 0);
  std::function<void(int, int, double)> visit = [&](int r, int size, double cost) {
    if (r == m.rows()) {
      if (size > best.size || (size == best.size && cost < best.cost)) best = {size, cost};
      return;
    }
    visit(r + 1, size, cost);
    for (int c = 0; c < m.cols(); ++c) {
      if (used[c] || !std::isfinite(m(r, c))) continue;
      used[c] = 1;
      visit(r + 1, size + 1, cost + m(r, c));
      used[c] = 0;
    }
  };
  visit(0, 0, 0.0);
  return best;
}

void ExpectConsistent(const CostMatrix& m, const Assignment& a) {
  ASSERT_EQ(static_cast<int>(a.col_of_row.size()), m.rows());
  ASSERT_EQ(static_cast<int>(a.row_of_col.size()), m.cols());
  int size = 0;
  double cost = 0;
  for (int r = 0; r < m.rows(); ++r) {
    const int c = a.col_of_row[r];
    if (c < 0) continue;
    ASSERT_LT(c, m.cols());
    EXPECT_EQ(a.row_of_col[c], r);
    EXPECT_TRUE(std::isfinite(m(r, c))) << "forbidden pair " << r << "," << c;
    ++size;
    cost += m(r, c);
  }
  for (int c = 0; c < m.cols(); ++c) {
    if (a.row_of_col[c] >= 0) {
      EXPECT_EQ(a.col_of_row[a.row_of_col[c]], c);
    }
  }
  EXPECT_EQ(a.size, size);
  EXPECT_DOUBLE_EQ(a.cost, cost);
}

TEST(AssignmentTest, MatchesBruteForceOnRandomSmallMatrices) {
  Rng rng(11, "test.assignment", "brute_force");
  for (int trial = 0; trial < 3000; ++trial) {
    const int rows = static_cast<int>(rng.UniformInt(0, 5));
    const int cols = static_cast<int>(rng.UniformInt(0, 5));
    const double p_forbidden = (trial % 4) * 0.25;
    const bool integer_costs = trial % 2 == 0;  // many exact ties
    CostMatrix m(rows, cols);
    for (int r = 0; r < rows; ++r) {
      for (int c = 0; c < cols; ++c) {
        if (rng.Bernoulli(p_forbidden)) {
          if (rng.Bernoulli(0.5)) m(r, c) = std::nan("");
          continue;
        }
        m(r, c) = integer_costs ? static_cast<double>(rng.UniformInt(-2, 3)) : rng.Uniform(-1, 3);
      }
    }
    const Assignment a = SolveAssignment(m);
    const BruteForce best = SolveByEnumeration(m);
    SCOPED_TRACE("trial " + std::to_string(trial) + ", " + std::to_string(rows) + " x " +
                 std::to_string(cols));
    ExpectConsistent(m, a);
    ASSERT_EQ(a.size, best.size);
    ASSERT_NEAR(a.cost, best.cost, 1e-9);
  }
}

TEST(AssignmentTest, PrefersMorePairsOverLowerCost) {
  CostMatrix m(2, 2);
  m(0, 0) = 0;
  m(0, 1) = 10;
  m(1, 0) = 1;  // (1, 1) forbidden: the cheap (0, 0) alone would leave row 1 out
  const Assignment a = SolveAssignment(m);
  EXPECT_EQ(a.size, 2);
  EXPECT_EQ(a.col_of_row, (std::vector<int>{1, 0}));
  EXPECT_DOUBLE_EQ(a.cost, 11);
}

TEST(AssignmentTest, BreaksTiesByScanOrder) {
  CostMatrix square(3, 3), wide(2, 4), tall(4, 2);
  for (CostMatrix* m : {&square, &wide, &tall}) {
    for (int r = 0; r < m->rows(); ++r) {
      for (int c = 0; c < m->cols(); ++c) (*m)(r, c) = 0;
    }
  }
  EXPECT_EQ(SolveAssignment(square).col_of_row, (std::vector<int>{0, 1, 2}));
  EXPECT_EQ(SolveAssignment(wide).col_of_row, (std::vector<int>{0, 1}));
  EXPECT_EQ(SolveAssignment(tall).row_of_col, (std::vector<int>{0, 1}));
}

TEST(AssignmentTest, EmptyAndAllForbidden) {
  EXPECT_EQ(SolveAssignment(CostMatrix(0, 3)).size, 0);
  const Assignment none = SolveAssignment(CostMatrix(3, 2));
  EXPECT_EQ(none.size, 0);
  EXPECT_EQ(none.col_of_row, (std::vector<int>{-1, -1, -1}));
  EXPECT_EQ(none.cost, 0);
}

// ------------------------------------------------------------ helpers

std::string DataPath(const std::string& relative) {
  return std::string(UAVTB_SOURCE_DIR) + "/tests/data/mot/" + relative;
}

MotRow Box(int frame, int id, double x, double y, double w, double h) {
  MotRow r;
  r.frame = frame;
  r.id = id;
  r.x = x;
  r.y = y;
  r.w = w;
  r.h = h;
  return r;
}

MotSummary Evaluate(const std::vector<MotRow>& gt, const std::vector<MotRow>& hyp) {
  StatusOr<MotSummary> s = EvaluateMot(gt, hyp);
  EXPECT_TRUE(s.ok()) << s.status().message();
  return s.ok() ? *s : MotSummary{};
}

// Two people walking apart for `frames` frames, 100 px tall.
std::vector<MotRow> TwoWalkers(int frames) {
  std::vector<MotRow> rows;
  for (int f = 1; f <= frames; ++f) {
    rows.push_back(Box(f, 1, 10 + 3 * f, 50, 40, 100));
    rows.push_back(Box(f, 2, 300 - 3 * f, 60, 40, 100));
  }
  return rows;
}

std::string WriteTemp(const std::string& name, const std::string& text) {
  const std::string path = (std::filesystem::path(::testing::TempDir()) / name).string();
  std::ofstream(path, std::ios::binary) << text;
  return path;
}

// ------------------------------------------------------------ published values

struct Published {
  double idf1, idp, idr, recall, precision;
  int gt, mt, pt, ml, fp, fn, idsw, fm;
  double mota, motp;
};

void ExpectPublished(const MotSummary& s, const Published& p) {
  EXPECT_NEAR(s.idf1, p.idf1, 1e-4);
  EXPECT_NEAR(s.idp, p.idp, 1e-4);
  EXPECT_NEAR(s.idr, p.idr, 1e-4);
  EXPECT_NEAR(s.recall, p.recall, 1e-4);
  EXPECT_NEAR(s.precision, p.precision, 1e-4);
  EXPECT_EQ(s.gt_ids, p.gt);
  EXPECT_EQ(s.mostly_tracked, p.mt);
  EXPECT_EQ(s.partially_tracked, p.pt);
  EXPECT_EQ(s.mostly_lost, p.ml);
  EXPECT_EQ(s.false_positives, p.fp);
  EXPECT_EQ(s.misses, p.fn);
  EXPECT_EQ(s.id_switches, p.idsw);
  EXPECT_EQ(s.fragmentations, p.fm);
  EXPECT_NEAR(s.mota, p.mota, 1e-4);
  EXPECT_NEAR(s.motp, p.motp, 1e-4);
}

MotSummary EvaluateSequence(const std::string& sequence) {
  StatusOr<std::vector<MotRow>> gt = ReadMotFile(DataPath(sequence + "/gt.txt"));
  StatusOr<std::vector<MotRow>> hyp = ReadMotFile(DataPath(sequence + "/test.txt"));
  EXPECT_TRUE(gt.ok()) << gt.status().message();
  EXPECT_TRUE(hyp.ok()) << hyp.status().message();
  if (!gt.ok() || !hyp.ok()) return {};
  return Evaluate(*gt, *hyp);
}

// py-motmetrics' reference values (tests/data/mot/README.md).
TEST(MotMetricsTest, ReproducesPyMotmetricsOnTudCampus) {
  const MotSummary s = EvaluateSequence("TUD-Campus");
  EXPECT_EQ(s.frames, 71);
  EXPECT_EQ(s.gt_boxes, 359);
  EXPECT_EQ(s.hyp_boxes, 222);
  ExpectPublished(s, {.557659, .729730, .451253, .582173, .941441, 8, 1, 6, 1, 13, 150, 7, 7,
                      .526462, .277201});
  // The identity counts behind IDF1 are integers: IDTP = IDR * 359.
  EXPECT_EQ(s.idtp, 162);
  EXPECT_EQ(s.idfn, 359 - 162);
  EXPECT_EQ(s.idfp, 222 - 162);
}

// The second row of the same py-motmetrics reference (test_metrics.py,
// test_motchallenge_files), which checks it to 1e-3.
TEST(MotMetricsTest, ReproducesPyMotmetricsOnTudStadtmitte) {
  ExpectPublished(
      EvaluateSequence("TUD-Stadtmitte"),
      {.644619, .819760, .531142, .608997, .939920, 10, 5, 4, 1, 45, 452, 7, 6, .564014, .345904});
}

TEST(MotMetricsTest, TableHasOneRowOfValues) {
  const std::string table = MotSummaryTable(EvaluateSequence("TUD-Campus"));
  EXPECT_EQ(std::count(table.begin(), table.end(), '\n'), 3) << table;
  EXPECT_EQ(table.rfind("| IDF1", 0), 0u) << table;
  EXPECT_NE(table.find("0.557659"), std::string::npos) << table;
  EXPECT_NE(table.find("| 150 |"), std::string::npos) << table;
}

// ------------------------------------------------------------ hand-made cases

TEST(MotMetricsTest, PerfectTracker) {
  const std::vector<MotRow> gt = TwoWalkers(10);
  const MotSummary s = Evaluate(gt, gt);
  EXPECT_EQ(s.matched, 20);
  EXPECT_EQ(s.false_positives + s.misses + s.id_switches + s.fragmentations, 0);
  EXPECT_DOUBLE_EQ(s.mota, 1);
  EXPECT_DOUBLE_EQ(s.motp, 0);
  EXPECT_DOUBLE_EQ(s.idf1, 1);
  EXPECT_DOUBLE_EQ(s.idp, 1);
  EXPECT_DOUBLE_EQ(s.idr, 1);
  EXPECT_EQ(s.mostly_tracked, 2);
  EXPECT_DOUBLE_EQ(s.detection.f_score, 1);
}

TEST(MotMetricsTest, SwappedIdentitiesCountSwitches) {
  const std::vector<MotRow> gt = TwoWalkers(6);
  std::vector<MotRow> hyp = gt;
  for (MotRow& r : hyp) {
    r.id += 10;
    if (r.frame > 3) r.id = r.id == 11 ? 12 : 11;  // the tracker swaps its ids at frame 4
  }
  const MotSummary s = Evaluate(gt, hyp);
  EXPECT_EQ(s.id_switches, 2);
  EXPECT_EQ(s.false_positives + s.misses + s.fragmentations, 0);
  EXPECT_DOUBLE_EQ(s.mota, 1 - 2.0 / 12);
  EXPECT_DOUBLE_EQ(s.recall, 1);
  // Each true id shares 3 of its 6 frames with its best hypothesis.
  EXPECT_EQ(s.idtp, 6);
  EXPECT_DOUBLE_EQ(s.idf1, 0.5);
}

TEST(MotMetricsTest, EmptyHypotheses) {
  const MotSummary s = Evaluate(TwoWalkers(5), {});
  EXPECT_EQ(s.misses, 10);
  EXPECT_EQ(s.false_positives, 0);
  EXPECT_EQ(s.matched, 0);
  EXPECT_EQ(s.mostly_lost, 2);
  EXPECT_DOUBLE_EQ(s.mota, 0);
  EXPECT_DOUBLE_EQ(s.recall, 0);
  EXPECT_DOUBLE_EQ(s.idf1, 0);
  EXPECT_DOUBLE_EQ(s.idr, 0);
  EXPECT_TRUE(std::isnan(s.precision));  // 0 / 0, as py-motmetrics reports it
  EXPECT_TRUE(std::isnan(s.motp));
  EXPECT_TRUE(std::isnan(s.idp));
  const std::string table = MotSummaryTable(s);
  EXPECT_NE(table.find(" - |"), std::string::npos) << table;
  EXPECT_EQ(table.find("nan"), std::string::npos) << table;

  StatusOr<std::vector<MotRow>> empty = ParseMotText("\n  \n", "test.txt");
  ASSERT_TRUE(empty.ok());
  EXPECT_TRUE(empty->empty());
}

TEST(MotMetricsTest, MatchesUpToIouOneHalfInclusive) {
  // Ground truth 10 x 10; a hypothesis of width w inside it has IoU w / 10.
  auto score = [](double w) {
    return Evaluate({Box(1, 1, 0, 0, 10, 10)}, {Box(1, 7, 0, 0, w, 10)});
  };
  EXPECT_EQ(score(5).matched, 1);  // IoU 0.5 exactly: distance 0.5 is not > 0.5
  EXPECT_DOUBLE_EQ(score(5).motp, 0.5);
  EXPECT_EQ(score(5.001).matched, 1);
  EXPECT_EQ(score(4.999).matched, 0);
  EXPECT_EQ(score(4.999).false_positives, 1);
  EXPECT_EQ(score(4.999).misses, 1);
  EXPECT_EQ(score(5).detection.true_positives, 1);
  EXPECT_EQ(score(4.999).detection.true_positives, 0);
}

TEST(MotMetricsTest, KeepsPreviousMatchOverCloserHypothesis) {
  // Frame 2: hypothesis 8 fits better, but 7 is still within reach (CLEAR-MOT
  // keeps established correspondences).
  const std::vector<MotRow> gt = {Box(1, 1, 0, 0, 10, 10), Box(2, 1, 0, 0, 10, 10)};
  const std::vector<MotRow> hyp = {Box(1, 7, 0, 0, 10, 9), Box(2, 7, 0, 0, 10, 7),
                                   Box(2, 8, 0, 0, 10, 10)};
  const MotSummary s = Evaluate(gt, hyp);
  EXPECT_EQ(s.id_switches, 0);
  EXPECT_EQ(s.false_positives, 1);
  EXPECT_NEAR(s.motp, (0.1 + 0.3) / 2, 1e-12);
}

TEST(MotMetricsTest, ReassignsOptimallyAfterAMiss) {
  // Only the previous frame's correspondences are carried forward: after the
  // miss in frame 2 the closer hypothesis 8 wins, a switch from 7.
  const std::vector<MotRow> gt = {Box(1, 1, 0, 0, 10, 10), Box(2, 1, 0, 0, 10, 10),
                                  Box(3, 1, 0, 0, 10, 10)};
  const std::vector<MotRow> hyp = {Box(1, 7, 0, 0, 10, 10), Box(3, 7, 0, 0, 10, 7),
                                   Box(3, 8, 0, 0, 10, 10)};
  const MotSummary s = Evaluate(gt, hyp);
  EXPECT_EQ(s.misses, 1);
  EXPECT_EQ(s.id_switches, 1);
  EXPECT_EQ(s.false_positives, 1);
  EXPECT_EQ(s.fragmentations, 1);
  EXPECT_DOUBLE_EQ(s.motp, 0);
}

TEST(MotMetricsTest, FragmentationsInsideTheTrackSpanOnly) {
  std::vector<MotRow> gt, hyp;
  for (int f = 1; f <= 8; ++f) gt.push_back(Box(f, 1, 0, 0, 10, 10));
  for (int f : {2, 3, 5, 6}) hyp.push_back(Box(f, 4, 0, 0, 10, 10));  // missed 1, 4, 7, 8
  const MotSummary s = Evaluate(gt, hyp);
  EXPECT_EQ(s.fragmentations, 1);
  EXPECT_EQ(s.misses, 4);
  EXPECT_EQ(s.partially_tracked, 1);  // tracked half the time
}

TEST(MotMetricsTest, DetectionScores) {
  const std::vector<MotRow> gt = {Box(1, -1, 0, 0, 10, 10), Box(1, -1, 50, 0, 10, 10),
                                  Box(2, -1, 0, 0, 10, 10)};
  const std::vector<MotRow> det = {Box(1, -1, 1, 0, 10, 10), Box(1, -1, 100, 0, 10, 10),
                                   Box(3, -1, 0, 0, 10, 10)};
  StatusOr<DetectionScore> d = EvaluateDetections(gt, det);
  ASSERT_TRUE(d.ok()) << d.status().message();
  EXPECT_EQ(d->true_positives, 1);
  EXPECT_EQ(d->false_positives, 2);
  EXPECT_EQ(d->false_negatives, 2);
  EXPECT_DOUBLE_EQ(d->precision, 1.0 / 3);
  EXPECT_DOUBLE_EQ(d->recall, 1.0 / 3);
  EXPECT_DOUBLE_EQ(d->f_score, 1.0 / 3);
}

TEST(MotMetricsTest, RejectsRepeatedIdsAndBadOptions) {
  StatusOr<MotSummary> dup = EvaluateMot({Box(3, 2, 0, 0, 1, 1), Box(3, 2, 5, 0, 1, 1)}, {});
  ASSERT_FALSE(dup.ok());
  EXPECT_EQ(dup.status().message(), "ground truth: frame 3 has id 2 more than once");
  MotOptions bad;
  bad.max_distance = 1.5;
  EXPECT_FALSE(EvaluateMot({}, {}, bad).ok());
  EXPECT_FALSE(EvaluateDetections({}, {}, bad).ok());
}

// ------------------------------------------------------------ text I/O

TEST(MotIoTest, ParsesOptionalAndExtraColumns) {
  StatusOr<std::vector<MotRow>> rows = ParseMotText(
      "1,3,113.84,274.5,57.307,130.05\r\n"
      "\n"
      "2, 4, 1, 2, 3, 4, 0.9, 5, 6, 7, 8, 9\n"
      "3 5 1e1 2 3 4 1\n",
      "in.txt");
  ASSERT_TRUE(rows.ok()) << rows.status().message();
  ASSERT_EQ(rows->size(), 3u);
  EXPECT_EQ((*rows)[0].id, 3);
  EXPECT_DOUBLE_EQ((*rows)[0].x, 113.84);
  EXPECT_DOUBLE_EQ((*rows)[0].h, 130.05);
  EXPECT_EQ((*rows)[0].conf, -1);
  EXPECT_EQ((*rows)[1].frame, 2);
  EXPECT_DOUBLE_EQ((*rows)[1].conf, 0.9);
  EXPECT_DOUBLE_EQ((*rows)[1].world_z, 7);
  EXPECT_DOUBLE_EQ((*rows)[2].x, 10);
  EXPECT_DOUBLE_EQ((*rows)[2].conf, 1);
}

TEST(MotIoTest, FormatReadsBackExactly) {
  StatusOr<std::vector<MotRow>> rows = ReadMotFile(DataPath("TUD-Campus/test.txt"));
  ASSERT_TRUE(rows.ok()) << rows.status().message();
  const std::string text = FormatMotRows(*rows);
  EXPECT_EQ(text.substr(0, text.find('\n')), "1,3,113.84,274.5,57.307,130.05,-1,-1,-1,-1");
  StatusOr<std::vector<MotRow>> again = ParseMotText(text, "formatted");
  ASSERT_TRUE(again.ok()) << again.status().message();
  ASSERT_EQ(again->size(), rows->size());
  for (size_t k = 0; k < rows->size(); ++k) {
    const MotRow &a = (*rows)[k], &b = (*again)[k];
    EXPECT_TRUE(a.frame == b.frame && a.id == b.id && a.x == b.x && a.y == b.y && a.w == b.w &&
                a.h == b.h && a.conf == b.conf && a.world_x == b.world_x &&
                a.world_y == b.world_y && a.world_z == b.world_z)
        << "row " << k;
  }
}

TEST(MotIoTest, BadFilesNameFileLineAndColumn) {
  struct Case {
    const char* text;
    const char* message;  // after "<path>:"
  };
  const Case cases[] = {
      {"1,1,1,1,1,1\n2,1,abc,1,1,1\n", "2: key 'column 3 (x)': not a number: 'abc'"},
      {"\n1,1,1,1,-3,1\n", "2: key 'column 5 (w)': negative width -3"},
      {"1,1,1,1,3,-0.5\n", "1: key 'column 6 (h)': negative height -0.5"},
      {"1,1,1,1,1\n",
       "1: key 'column 6 (h)': missing: a row needs at least 6 columns "
       "(frame,id,x,y,w,h), this one has 5"},
      {"1.5,1,1,1,1,1\n", "1: key 'column 1 (frame)': not an integer: 1.5"},
      {"1,1,1,,1,1\n", "1: key 'column 4 (y)': empty"},
      {"1,1,1,1,1,1,nan\n", "1: key 'column 7 (conf)': not a number: 'nan'"},
  };
  for (const Case& c : cases) {
    const std::string path = WriteTemp("bad_mot.txt", c.text);
    StatusOr<std::vector<MotRow>> rows = ReadMotFile(path);
    ASSERT_FALSE(rows.ok()) << c.text;
    EXPECT_FALSE(rows.status().internal());
    EXPECT_EQ(rows.status().message(), path + ":" + c.message);
  }
  StatusOr<std::vector<MotRow>> missing = ReadMotFile(DataPath("no/such/file.txt"));
  ASSERT_FALSE(missing.ok());
  EXPECT_EQ(missing.status().message(), DataPath("no/such/file.txt") + ": cannot open the file");
}

}  // namespace
}  // namespace uavtb::perception
