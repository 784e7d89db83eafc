// eval-leader's outputs: Table 2 (identification) and Table 3 / 4 (pose) as
// CSV, Markdown and PNG with the paper's values beside ours, the accuracy per
// test level, every query, eval.json and timing-free summaries.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "eval_internal.h"
#include "uavtb/core/atomic_file.h"

namespace uavtb::workflows::leader_eval {
namespace {

namespace fs = std::filesystem;
using Json = nlohmann::ordered_json;
using leader_internal::DbLabels;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr int kColumns = kTestCount + 1;  // the tests, then scale 0.7-1.2
const char* const kColumnTitles[kColumns] = {"scale", "Gaussian",  "Poisson",      "speckle",
                                             "blur",  "occlusion", "scale 0.7-1.2"};
const char* const kColumnKeys[kColumns] = {"scale", "gaussian",  "poisson",      "speckle",
                                           "blur",  "occlusion", "scale_0.7-1.2"};

// A value of the paper as the issue that asks for the reproduction quotes
// it: a number, a range ("roughly 81-96 %"), or nothing (n/a).
struct PaperCell {
  double lo = kNaN, hi = kNaN;
  const char* text = "n/a";
};
constexpr PaperCell kNa{};

// Table 2: ZM 99 / 100 / 100 / 97 / 100 / 57.5 %, SIFT and ASIFT 100 % in
// every column; no numbers for HM and CRM.
PaperCell IdentPaper(const std::string& method, int column) {
  static const PaperCell kZm[kColumns] = {{99, 99, "99"},
                                          {100, 100, "100"},
                                          {100, 100, "100"},
                                          {97, 97, "97"},
                                          {100, 100, "100"},
                                          {57.5, 57.5, "57.5"},
                                          kNa};
  if (method == "ZM") return kZm[column];
  if ((method == "SIFT" || method == "ASIFT") && column < kTestCount) return {100, 100, "100"};
  return kNa;
}

// Tables 3 and 4: Zernike best, roughly 81-96 % across the distortions,
// about 52-54 % under occlusion, 100 % for scale 0.7-1.2 without distortion.
PaperCell PosePaper(const std::string& method, int column) {
  if (method != "ZM") return kNa;
  switch (column) {
    case kScale:
      return kNa;
    case kOcclusion:
      return {52, 54, "52-54 (about)"};
    case kTestCount:
      return {100, 100, "100"};
    default:
      return {81, 96, "81-96 (range)"};
  }
}

std::string Percent(double v) {
  if (!std::isfinite(v)) return "n/a";
  char buf[16];
  std::snprintf(buf, sizeof buf, "%.1f", v);
  return buf;
}

// Accuracy of record field `field` per column, over one set's queries.
std::vector<double> Accuracy(const std::vector<Query>& queries,
                             const std::vector<std::vector<double>>& records, int set, int field) {
  std::vector<double> hits(kColumns, 0), n(kColumns, 0);
  for (size_t i = 0; i < queries.size(); ++i) {
    const Query& q = queries[i];
    const double v = records[i][field];
    if (q.set != set || !std::isfinite(v)) continue;
    hits[q.test] += v;
    n[q.test] += 1;
    if (q.test == kScale && q.level.a >= 0.7 - 1e-9 && q.level.a <= 1.2 + 1e-9) {
      hits[kTestCount] += v;
      n[kTestCount] += 1;
    }
  }
  std::vector<double> out(kColumns);
  for (int c = 0; c < kColumns; ++c) out[c] = n[c] > 0 ? 100.0 * hits[c] / n[c] : kNaN;
  return out;
}

struct TableSpec {
  std::string stem, title, note;
  std::vector<std::string> methods;
  std::vector<std::vector<double>> ours;
  PaperCell (*paper)(const std::string&, int);
  std::vector<std::pair<std::string, std::vector<double>>> extra;  // more "ours" rows
};

Status WriteTable(const TableSpec& t, const fs::path& dir, std::vector<fs::path>* files) {
  std::string csv = "method,source";
  std::string md = "# " + t.title + "\n\n" + t.note + "\n\n| method | |";
  std::string rule = "|---|---|";
  for (int c = 0; c < kColumns; ++c) {
    csv += std::string(",") + kColumnKeys[c];
    md += std::string(" ") + kColumnTitles[c] + " |";
    rule += "---:|";
  }
  csv += "\n";
  md += "\n" + rule + "\n";
  auto row = [&](const std::string& method, const std::string& source,
                 const std::vector<std::string>& cells) {
    csv += method + "," + source;
    md += "| " + method + " | " + source + " |";
    for (const std::string& s : cells) {
      csv += "," + s;
      md += " " + s + " |";
    }
    csv += "\n";
    md += "\n";
  };
  std::vector<ChartBar> bars;
  for (size_t m = 0; m < t.methods.size(); ++m) {
    std::vector<std::string> ours, paper;
    ChartBar bar{t.methods[m], t.ours[m], {}};
    for (int c = 0; c < kColumns; ++c) {
      ours.push_back(Percent(t.ours[m][c]));
      const PaperCell p = t.paper(t.methods[m], c);
      paper.push_back(p.text);
      bar.paper.push_back({p.lo, p.hi});
    }
    row(t.methods[m], "ours", ours);
    row(t.methods[m], "paper", paper);
    bars.push_back(bar);
  }
  for (const auto& [name, values] : t.extra) {
    std::vector<std::string> cells;
    for (double v : values) cells.push_back(Percent(v));
    row(name, "ours", cells);
  }
  for (const auto& [ext, text] : {std::pair{".csv", csv}, std::pair{".md", md}}) {
    const fs::path p = dir / (t.stem + ext);
    if (Status st = WriteFileAtomic(p, text); !st.ok()) return st;
    files->push_back(p);
  }
  std::vector<std::string> columns(kColumnTitles, kColumnTitles + kColumns);
  const fs::path png = dir / (t.stem + ".png");
  if (Status st = WriteBarChart(t.title, columns, bars, png); !st.ok()) return st;
  files->push_back(png);
  return Status::Ok();
}

std::string Num(double v) { return std::isfinite(v) ? FormatNumber(v) : std::string(); }

// Every query: which image, which level, the record.
Status WriteQueries(const EvalContext& c, const std::vector<Query>& queries,
                    const std::vector<std::vector<double>>& records, int set,
                    const fs::path& path) {
  std::string csv =
      set == kPose
          ? "test,query,image,pitch_deg,yaw_deg,roll_deg,level,HM,CRM,ZM,ZM_DM642,"
            "HM_step,CRM_step,ZM_step,ZM_DM642_step,ZM_scale,fused,fused_step,part_iou,"
            "part_side,ZM_iou\n"
          : "test,query,image,class,level,HM,CRM,ZM,SIFT,ASIFT,ZM_class,SIFT_class,fused,"
            "fused_class,ZM_margin,SIFT_margin,SIFT_matches\n";
  const int fields = set == kPose ? kRecordWidth : kIdentFields;
  const DbLabels& l = c.labels(set);
  for (size_t i = 0; i < queries.size(); ++i) {
    const Query& q = queries[i];
    if (q.set != set) continue;
    const auto& v = l.views[q.view];
    csv += LeaderTestNames()[q.test] + "," + std::to_string(q.index) + "," + v.image + ",";
    csv += set == kPose ? Num(v.angles.pitch_deg) + "," + Num(v.angles.yaw_deg) + "," +
                              Num(v.angles.roll_deg)
                        : v.class_name;
    csv += "," + LevelText(q.test, q.level);
    const auto& r = records[i];
    for (int k = 0; k < fields; ++k) {
      const bool is_class = set == kIdentification && (k == kIdentZmClass ||
                                                       k == kIdentSiftClass ||
                                                       k == kIdentFusedClass);
      if (set == kPose && k == kPoseFusedSide && std::isfinite(r[k])) {
        csv += std::string(",") +
               perception::CutSideName(static_cast<perception::CutSide>(static_cast<int>(r[k])));
      } else if (is_class) {
        csv += "," + (r[k] >= 0 ? l.classes[static_cast<size_t>(r[k])] : std::string());
      } else {
        csv += "," + Num(r[k]);
      }
    }
    csv += "\n";
  }
  return WriteFileAtomic(path, csv);
}

// Accuracy per test level: set, test, level, method, queries, percent.
std::string LevelRows(const std::vector<Query>& queries,
                      const std::vector<std::vector<double>>& records, int set,
                      const std::vector<std::string>& methods, const std::vector<int>& fields) {
  std::string csv;
  const std::string name = set == kPose ? "pose" : "identification";
  for (int t = 0; t < kTestCount; ++t) {
    for (const Level& level : Levels(t)) {
      std::vector<double> hits(methods.size(), 0);
      int n = 0;
      for (size_t i = 0; i < queries.size(); ++i) {
        const Query& q = queries[i];
        if (q.set != set || q.test != t || q.level.a != level.a || q.level.b != level.b) continue;
        ++n;
        for (size_t m = 0; m < methods.size(); ++m) {
          const double v = records[i][fields[m]];
          if (std::isfinite(v)) hits[m] += v;
        }
      }
      if (n == 0) continue;
      for (size_t m = 0; m < methods.size(); ++m) {
        csv += name + "," + LeaderTestNames()[t] + "," + LevelText(t, level) + "," + methods[m] +
               "," + std::to_string(n) + "," + Percent(100.0 * hits[m] / n) + "\n";
      }
    }
  }
  return csv;
}

Json RowsJson(const std::vector<LeaderAccuracyRow>& rows) {
  Json j = Json::object();
  for (const auto& r : rows) {
    Json cells = Json::object();
    for (int c = 0; c < kColumns; ++c) {
      cells[kColumnKeys[c]] = std::isfinite(r.percent[c]) ? Json(r.percent[c]) : Json(nullptr);
    }
    j[r.method] = cells;
  }
  return j;
}

// Test 1's scale estimate: the median of |m00(table) / m00(image) x s^2 - 1|
// over the ZM look-ups (the true ratio is 1 / s^2).
double ScaleError(const std::vector<Query>& queries,
                  const std::vector<std::vector<double>>& records) {
  std::vector<double> errors;
  for (size_t i = 0; i < queries.size(); ++i) {
    const Query& q = queries[i];
    if (q.set != kPose || q.test != kScale || !std::isfinite(records[i][kPoseScale])) continue;
    errors.push_back(std::abs(records[i][kPoseScale] * q.level.a * q.level.a - 1));
  }
  if (errors.empty()) return kNaN;
  std::nth_element(errors.begin(), errors.begin() + errors.size() / 2, errors.end());
  return errors[errors.size() / 2];
}

}  // namespace

Status WriteEvalOutputs(const LeaderEvalOptions& o, const EvalContext& c,
                        const std::vector<Query>& queries,
                        const std::vector<std::vector<double>>& records, LeaderEvalResult* result) {
  std::error_code ec;
  fs::create_directories(o.out_dir, ec);
  if (ec) return Status::Internal("cannot create " + o.out_dir.string());
  std::string levels = "set,test,level,method,queries,percent\n";
  const int n = o.images;
  if (c.identification()) {
    TableSpec t;
    t.stem = "table2_identification";
    t.title = "Table 2: identification accuracy (%), Database-3";
    const DbLabels& l = c.labels(kIdentification);
    t.note = std::to_string(l.classes.size()) + " classes x " +
             std::to_string(l.views.size() / l.classes.size()) + " views; " + std::to_string(n) +
             " queries per test (seed " + std::to_string(o.seed) +
             "), each a database image with one randomly drawn level of the test; a query is "
             "correct when the nearest entry (HM, CRM, ZM) or the image with most matched "
             "features (SIFT, ASIFT) is of its class." +
             (c.features() && c.asift_images() < n
                  ? " ASIFT on the first " + std::to_string(c.asift_images()) +
                        " queries of each test only (its cost)."
                  : std::string());
    const int methods = !c.features() ? 3 : (c.asift_images() > 0 ? kIdentMethods : 4);
    std::vector<int> fields;
    for (int m = 0; m < methods; ++m) fields.push_back(m);
    if (c.features()) {
      fields.push_back(kIdentFused);
      t.note +=
          " ZM + SIFT: ZM and SIFT fused by a confidence rule (SIFT's answer where it has at "
          "least " +
          std::to_string(c.fusion().min_matches) + " kept matches and " +
          FormatNumber(c.fusion().feature_margin) +
          " times any other class's, and ZM's second class is nearer than " +
          FormatNumber(c.fusion().moment_margin) +
          " times its first; ZM's otherwise), beside the paper's methods.";
    }
    for (int field : fields) {
      t.methods.push_back(field == kIdentFused ? kFusedIdentMethod : kIdentMethodNames[field]);
      t.ours.push_back(Accuracy(queries, records, kIdentification, field));
      result->identification.push_back({t.methods.back(), t.ours.back()});
    }
    t.paper = IdentPaper;
    if (Status st = WriteTable(t, o.out_dir, &result->files); !st.ok()) return st;
    levels += LevelRows(queries, records, kIdentification, t.methods, fields);
    const fs::path q = o.out_dir / "queries_identification.csv";
    if (Status st = WriteQueries(c, queries, records, kIdentification, q); !st.ok()) return st;
    result->files.push_back(q);
  }
  const DbLabels& pl = c.labels(kPose);
  TableSpec t;
  t.stem = o.db == 1 ? "table3_pose_db1" : "table4_pose_db2";
  t.title = std::string(o.db == 1 ? "Table 3" : "Table 4") + ": pose accuracy (%), Database-" +
            std::to_string(o.db);
  t.note = std::to_string(pl.views.size()) + " views (pitch, yaw, roll from " +
           FormatNumber(pl.grid.first_deg) + " deg in steps of " + FormatNumber(pl.grid.step_deg) +
           " deg); " + std::to_string(n) + " queries per test (seed " + std::to_string(o.seed) +
           "); correct when the nearest entry's pitch, yaw and roll all equal the true grid "
           "values. Rows '+-1 step': every angle within one grid step. The paper's values are "
           "the ranges quoted for Zernike moments; it gives no numbers for HM and CRM.";
  const int methods = c.dm642() ? kPoseMethods : kPoseMethods - 1;
  std::vector<int> fields;
  for (int m = 0; m < methods; ++m) {
    fields.push_back(m);
    t.methods.push_back(m < 3 ? leader_internal::kKinds[m].method : kDm642Method);
    t.ours.push_back(Accuracy(queries, records, kPose, m));
    result->pose.push_back({t.methods.back(), t.ours.back()});
  }
  fields.push_back(kPoseFused);
  t.methods.push_back(kFusedPoseMethod);
  t.ours.push_back(Accuracy(queries, records, kPose, kPoseFused));
  result->pose.push_back({t.methods.back(), t.ours.back()});
  for (int m = 0; m < methods; ++m) {
    t.extra.push_back(
        {t.methods[m] + " +-1 step", Accuracy(queries, records, kPose, kPoseStep + m)});
  }
  t.extra.push_back({std::string(kFusedPoseMethod) + " +-1 step",
                     Accuracy(queries, records, kPose, kPoseFusedStep)});
  t.note +=
      " ZM + visible part: ZM's entry, or the view whose part left visible after a straight "
      "cut from one side best overlaps the mask at the range prior (" +
      FormatNumber(o.range_prior) +
      " x the database's reference range, for every query), whichever overlaps better "
      "(silhouette_match.h), beside the paper's methods.";
  if (c.dm642()) {
    t.note +=
        " ZM (DM642): the same Zernike look-up on the DM642 fixed-point kernels (Q15 "
        "magnitudes on the 64 x 64 grid, integer distances; docs/dm642.md).";
  }
  t.paper = PosePaper;
  if (Status st = WriteTable(t, o.out_dir, &result->files); !st.ok()) return st;
  levels += LevelRows(queries, records, kPose, t.methods, fields);
  const fs::path q = o.out_dir / ("queries_pose_db" + std::to_string(o.db) + ".csv");
  if (Status st = WriteQueries(c, queries, records, kPose, q); !st.ok()) return st;
  result->files.push_back(q);
  if (Status st = WriteFileAtomic(o.out_dir / "levels.csv", levels); !st.ok()) return st;
  result->files.push_back(o.out_dir / "levels.csv");

  Json j;
  j["data"] = o.data_dir.string();
  j["db"] = o.db;
  j["images_per_test"] = n;
  j["seed"] = o.seed;
  j["range_prior"] = o.range_prior;
  j["tests"] = LeaderTestNames();
  if (c.identification()) {
    j["identification"] = RowsJson(result->identification);
    if (c.features()) {
      j["database3_features"] = {{"SIFT", c.feature_count(0)}, {"ASIFT", c.feature_count(1)}};
      j["asift_images_per_test"] = std::min(c.asift_images(), n);
    }
  }
  j["pose"] = RowsJson(result->pose);
  j["pose_scale_error_median"] = ScaleError(queries, records);
  if (Status st = WriteFileAtomic(o.out_dir / "eval.json", j.dump(2) + "\n"); !st.ok()) return st;
  result->files.push_back(o.out_dir / "eval.json");
  return Status::Ok();
}

}  // namespace uavtb::workflows::leader_eval
