// What a sweep writes (docs/sweep.md, Outputs), and its breakdown points.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <map>
#include <sstream>

#include "sweep/sweep_internal.h"
#include "uavtb/core/atomic_file.h"
#include "uavtb/scenarios/output/plot.h"
#include "uavtb/workflows/markup.h"

namespace uavtb::workflows::sweep_internal {
namespace {

namespace fs = std::filesystem;

// Line colours (BGR), one per variant and level of the other axes.
const cv::Scalar kColors[] = {{200, 80, 30}, {40, 140, 230}, {60, 160, 60}, {160, 60, 160},
                              {30, 30, 200}, {120, 120, 0},  {90, 90, 90}};

std::string Number(double v) {
  if (std::isnan(v)) return "nan";
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.9g", v);
  return buf;
}

std::string CsvField(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string q = "\"";
  for (const char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

// The levels of the axes after the first, and the runs' values along the
// first axis for one of them: values[level][seed].
struct Line {
  int variant = 0;
  SweepPoint others;
};

std::vector<Line> Lines(const SweepSpec& spec) {
  std::vector<Line> lines;
  SweepSpec rest = spec;
  rest.axes.erase(rest.axes.begin());
  const std::vector<SweepPoint> others =
      rest.axes.empty() ? std::vector<SweepPoint>{{}} : SweepGrid(rest);
  for (size_t v = 0; v < spec.variants.size(); ++v) {
    for (const SweepPoint& o : others) lines.push_back({static_cast<int>(v), o});
  }
  return lines;
}

bool OnLine(const SweepRun& r, const Line& l) {
  return r.variant == l.variant &&
         std::equal(l.others.begin(), l.others.end(), r.point.begin() + 1);
}

// values[level][seed] of metric m (an index into spec.metrics; -1: 1 when
// every bounded metric passes, 0 otherwise) on a line.
std::vector<std::vector<double>> Values(const SweepSpec& spec, const std::vector<SweepRun>& runs,
                                        const Line& line, int m) {
  std::vector<std::vector<double>> v(spec.axes[0].levels.size());
  for (const SweepRun& r : runs) {
    if (!OnLine(r, line)) continue;
    v[r.point[0]].push_back(m < 0 ? (r.pass ? 1.0 : 0.0) : r.values[m]);
  }
  return v;
}

std::string LineName(const SweepSpec& spec, const Line& l) {
  std::string s = spec.variants[l.variant].name;
  for (size_t i = 0; i < l.others.size(); ++i) {
    s += ", " + spec.axes[i + 1].label + " " + spec.axes[i + 1].levels[l.others[i]];
  }
  return s;
}

double Median(std::vector<double> v) {
  v.erase(std::remove_if(v.begin(), v.end(), [](double x) { return std::isnan(x); }), v.end());
  if (v.empty()) return std::nan("");
  std::sort(v.begin(), v.end());
  const size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

std::string Bound(const SweepMetric& m) {
  if (m.min && m.max) return "in [" + Number(*m.min) + ", " + Number(*m.max) + "]";
  if (m.max) return "<= " + Number(*m.max);
  if (m.min) return ">= " + Number(*m.min);
  return "";
}

std::string Csv(const SweepSpec& spec, const SweepResult& r) {
  std::string out = "variant";
  auto field = [&out](const std::string& f) {
    out += ',';
    out += f;
  };
  for (const SweepAxis& a : spec.axes) field(CsvField(a.key));
  field("seed");
  for (const SweepMetric& m : spec.metrics) field(m.metric);
  field("pass");
  out += '\n';
  for (const SweepRun& run : r.runs) {
    out += CsvField(spec.variants[run.variant].name);
    for (size_t i = 0; i < spec.axes.size(); ++i)
      field(CsvField(spec.axes[i].levels[run.point[i]]));
    field(std::to_string(run.seed));
    for (const double v : run.values) field(Number(v));
    field(run.pass ? "1" : "0");
    out += '\n';
  }
  return out;
}

Json BreakdownJson(const SweepSpec& spec, const SweepBreakdown& b) {
  Json others = Json::object();
  for (size_t i = 0; i < b.others.size(); ++i) {
    others[spec.axes[i + 1].key] = spec.axes[i + 1].levels[b.others[i]];
  }
  return {{"variant", spec.variants[b.variant].name},
          {"metric", b.metric},
          {"others", others},
          {"breaks_at", b.level ? Json(spec.axes[0].levels[*b.level]) : Json(nullptr)},
          {"failing_seeds", b.failing},
          {"seeds", b.seeds}};
}

std::string Summary(const SweepSpec& spec, const SweepBreakdown& b) {
  std::string line = spec.variants[b.variant].name;
  for (size_t i = 0; i < b.others.size(); ++i) {
    line += " (" + spec.axes[i + 1].label + " " + spec.axes[i + 1].levels[b.others[i]] + ")";
  }
  line += "  " + b.metric + ": ";
  if (b.level) {
    return line + "breaks at " + spec.axes[0].label + " " + spec.axes[0].levels[*b.level] + " (" +
           std::to_string(b.failing) + " of " + std::to_string(b.seeds) + " seeds fail)";
  }
  return line + "holds to the last level (" + spec.axes[0].levels.back() + ")";
}

Status WritePlot(const SweepSpec& spec, const SweepResult& r, int m, const fs::path& file) {
  const SweepMetric& metric = spec.metrics[m];
  scenarios::PlotSpec plot;
  plot.title = spec.name + ": " + metric.metric;
  plot.x_label = spec.axes[0].label;
  plot.y_label = metric.metric;
  const std::vector<Line> lines = Lines(spec);
  for (size_t k = 0; k < lines.size(); ++k) {
    const cv::Scalar color = kColors[k % std::size(kColors)];
    const std::vector<std::vector<double>> v = Values(spec, r.runs, lines[k], m);
    scenarios::PlotSeries median{LineName(spec, lines[k]), {}, {}, color};
    scenarios::PlotBand band{{}, {}, {}, color};
    for (size_t level = 0; level < v.size(); ++level) {
      const double x = LevelX(spec.axes[0], static_cast<int>(level));
      median.x.push_back(x);
      median.y.push_back(Median(v[level]));
      const auto [lo, hi] = std::minmax_element(v[level].begin(), v[level].end());
      band.x.push_back(x);
      band.lo.push_back(lo == v[level].end() ? std::nan("") : *lo);
      band.hi.push_back(hi == v[level].end() ? std::nan("") : *hi);
    }
    if (const std::optional<int> at = BreakdownLevel(metric, v)) {
      plot.vlines.push_back({median.x[*at], "breaks: " + median.label, color});
    }
    scenarios::PlotSeries dots{"", median.x, median.y, color};
    dots.points = true;
    plot.bands.push_back(std::move(band));
    plot.series.insert(plot.series.begin() + static_cast<long>(k), std::move(median));
    plot.series.push_back(std::move(dots));
  }
  if (metric.max) plot.hlines.push_back({*metric.max, "max " + Number(*metric.max)});
  if (metric.min) plot.hlines.push_back({*metric.min, "min " + Number(*metric.min)});
  // A metric that spans more than two decades, all of it positive (a
  // formation error of 0.7 m held and of 150 m lost), on a log axis, so
  // that the levels it holds at stay readable.
  double lo = std::numeric_limits<double>::infinity(), hi = 0;
  bool positive = true;
  for (const scenarios::PlotBand& b : plot.bands) {
    for (const std::vector<double>* v : {&b.lo, &b.hi}) {
      for (double y : *v) {
        if (!std::isfinite(y)) continue;
        positive = positive && y > 0;
        lo = std::min(lo, y);
        hi = std::max(hi, y);
      }
    }
  }
  plot.log_y = positive && hi > 100 * lo;
  return scenarios::WritePlotPng(plot, file);
}

std::string HtmlPage(const SweepSpec& spec, const SweepResult& r,
                     const std::vector<std::string>& plots) {
  std::ostringstream h;
  h << "<!DOCTYPE html><html><head><meta charset=\"utf-8\"><title>" << EscapeMarkup(spec.name)
    << "</title><style>body{font-family:sans-serif;margin:2em}table{border-collapse:collapse}"
       "td,th{border:1px solid #ccc;padding:3px 8px;text-align:right}.fail{color:#b00}"
       "</style></head><body>\n<h1>Sweep "
    << EscapeMarkup(spec.name) << "</h1>\n<p>" << spec.variants.size() << " variant(s), "
    << SweepGrid(spec).size() << " point(s), seeds";
  for (const auto s : spec.seeds) h << " " << s;
  h << "; " << r.runs.size() << " runs.</p>\n<h2>Breakdown points</h2>\n<p>The first level of "
    << EscapeMarkup(spec.axes[0].label)
    << " at which the bound fails for the majority of the seeds.</p>\n<table><tr><th>variant</th>"
       "<th>metric</th><th>bound</th><th>breaks at</th><th>seeds failing</th></tr>\n";
  for (const SweepBreakdown& b : r.breakdowns) {
    std::string bound;
    for (const SweepMetric& m : spec.metrics) {
      if (m.metric == b.metric) bound = Bound(m);
    }
    h << "<tr><td>" << EscapeMarkup(LineName(spec, {b.variant, b.others})) << "</td><td>" << EscapeMarkup(b.metric)
      << "</td><td>" << EscapeMarkup(b.metric == "all" ? "every bound" : bound) << "</td><td"
      << (b.level ? " class=\"fail\">" + EscapeMarkup(spec.axes[0].levels[*b.level])
                  : ">holds (" + EscapeMarkup(spec.axes[0].levels.back()) + ")")
      << "</td><td>" << b.failing << " / " << b.seeds << "</td></tr>\n";
  }
  h << "</table>\n";
  for (const std::string& p : plots) h << "<p><img src=\"" << EscapeMarkup(p) << "\"></p>\n";
  h << "<h2>Runs</h2>\n<p>The same as <a href=\"sweep.csv\">sweep.csv</a>.</p>\n<table><tr>"
       "<th>variant</th>";
  for (const SweepAxis& a : spec.axes) h << "<th>" << EscapeMarkup(a.label) << "</th>";
  h << "<th>seed</th>";
  for (const SweepMetric& m : spec.metrics) h << "<th>" << EscapeMarkup(m.metric) << "</th>";
  h << "</tr>\n";
  for (const SweepRun& run : r.runs) {
    h << "<tr><td>" << EscapeMarkup(spec.variants[run.variant].name) << "</td>";
    for (size_t i = 0; i < spec.axes.size(); ++i) {
      h << "<td>" << EscapeMarkup(spec.axes[i].levels[run.point[i]]) << "</td>";
    }
    h << "<td>" << run.seed << "</td>";
    for (size_t m = 0; m < run.values.size(); ++m) {
      h << "<td" << (spec.metrics[m].Passes(run.values[m]) ? "" : " class=\"fail\"") << ">"
        << Number(run.values[m]) << "</td>";
    }
    h << "</tr>\n";
  }
  h << "</table></body></html>\n";
  return h.str();
}

}  // namespace

double LevelX(const SweepAxis& axis, int level) {
  const std::string& text = axis.levels[level];
  if (text == "none") return 0.0;
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  return end != text.c_str() && *end == '\0' ? v : static_cast<double>(level);
}

std::string ReadText(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::vector<SweepBreakdown> Breakdowns(const SweepSpec& spec, const std::vector<SweepRun>& runs) {
  std::vector<SweepBreakdown> out;
  for (const Line& line : Lines(spec)) {
    auto add = [&](const std::string& name, const SweepMetric& metric, int m) {
      const std::vector<std::vector<double>> v = Values(spec, runs, line, m);
      SweepBreakdown b{line.variant,
                       name,
                       line.others,
                       BreakdownLevel(metric, v),
                       0,
                       static_cast<int>(spec.seeds.size())};
      if (b.level) {
        for (const double x : v[*b.level]) b.failing += !metric.Passes(x);
      }
      out.push_back(b);
    };
    for (size_t m = 0; m < spec.metrics.size(); ++m) {
      if (spec.metrics[m].bounded())
        add(spec.metrics[m].metric, spec.metrics[m], static_cast<int>(m));
    }
    // "all": a run passes when every bounded metric does (1), else 0.
    SweepMetric all{"all", 0.5, std::nullopt};
    add("all", all, -1);
  }
  return out;
}

Status WriteOutputs(const SweepSpec& spec, const SweepResult& r) {
  const fs::path& dir = r.out_dir;
  if (Status st = WriteFileAtomic(dir / "sweep.csv", Csv(spec, r)); !st.ok()) return st;
  std::vector<std::string> plots;
  for (size_t m = 0; m < spec.metrics.size(); ++m) {
    const std::string file = "sweep_" + spec.metrics[m].metric + ".png";
    if (Status st = WritePlot(spec, r, static_cast<int>(m), dir / file); !st.ok()) return st;
    plots.push_back(file);
  }
  Json j;
  j["name"] = spec.name;
  j["spec"] = spec.text;
  Json variants = Json::array();
  for (const SweepVariant& v : spec.variants) variants.push_back(v.name);
  j["variants"] = variants;
  Json axes = Json::array();
  for (const SweepAxis& a : spec.axes) {
    axes.push_back({{"key", a.key}, {"label", a.label}, {"levels", a.levels}});
  }
  j["axes"] = axes;
  j["seeds"] = spec.seeds;
  Json breakdowns = Json::array();
  for (const SweepBreakdown& b : r.breakdowns) breakdowns.push_back(BreakdownJson(spec, b));
  j["breakdowns"] = breakdowns;
  j["files"] = {{"csv", "sweep.csv"}, {"plots", plots}, {"html", "report.html"}};
  if (Status st = WriteJsonFile(dir / "sweep.json", j); !st.ok()) return st;
  return WriteFileAtomic(dir / "report.html", HtmlPage(spec, r, plots));
}

}  // namespace uavtb::workflows::sweep_internal

namespace uavtb::workflows {

std::string SweepSummary(const SweepSpec& spec, const SweepResult& result) {
  std::string out = spec.name + ": " + std::to_string(result.runs.size()) + " runs (" +
                    std::to_string(result.ran) + " run now, " + std::to_string(result.reused) +
                    " reused)\n";
  for (const SweepBreakdown& b : result.breakdowns) {
    out += "  " + sweep_internal::Summary(spec, b) + "\n";
  }
  return out;
}

}  // namespace uavtb::workflows
