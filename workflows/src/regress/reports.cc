// JUnit XML, the text summary and the HTML report of a regression run.
#include <cmath>
#include <cstdio>
#include <sstream>

#include "regress/regress_internal.h"
#include "uavtb/workflows/markup.h"

namespace uavtb::workflows::regress_internal {

namespace fs = std::filesystem;

namespace {

std::string Bound(const RegressCheck& c) {
  std::string b;
  if (c.min) b += ">= " + FormatNumber(*c.min);
  if (c.min && c.max) b += ", ";
  if (c.max) b += "<= " + FormatNumber(*c.max);
  return b;
}

std::string CheckText(const RegressCheck& c) {
  if (c.metric == "(baseline)")
    return "no baseline entry for this run (run with --update-baseline)";
  return c.kind + " " + c.metric + " = " + FormatNumber(c.value) + ", bound " + Bound(c);
}

}  // namespace

std::string JunitXml(const RegressResult& r, double wall_s) {
  int failures = 0, errors = 0;
  for (const auto& run : r.runs) {
    if (!run.error.empty()) {
      ++errors;
    } else if (!run.pass) {
      ++failures;
    }
  }
  std::ostringstream x;
  x << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  x << "<testsuites name=\"uavtb regress\" tests=\"" << r.runs.size() << "\" failures=\""
    << failures << "\" errors=\"" << errors << "\" time=\"" << FormatNumber(wall_s) << "\">\n";
  x << "  <testsuite name=\"scenarios\" tests=\"" << r.runs.size() << "\" failures=\"" << failures
    << "\" errors=\"" << errors << "\" skipped=\"0\" time=\"" << FormatNumber(wall_s) << "\">\n";
  for (const auto& run : r.runs) {
    x << "    <testcase classname=\"" << EscapeMarkup(run.scenario) << "\" name=\"seed" << run.seed
      << "\" file=\"" << EscapeMarkup(run.file.string()) << "\" time=\"" << FormatNumber(run.wall_s)
      << "\">\n";
    if (!run.error.empty()) {
      x << "      <error message=\"" << EscapeMarkup(run.error) << "\" type=\"run\"/>\n";
    }
    for (const auto& c : run.checks) {
      if (c.pass) continue;
      x << "      <failure message=\"" << EscapeMarkup(CheckText(c)) << "\" type=\"" << c.kind << "\">"
        << EscapeMarkup(CheckText(c)) << "</failure>\n";
    }
    x << "      <system-out>" << EscapeMarkup((run.dir / "run.log").string()) << "</system-out>\n";
    x << "    </testcase>\n";
  }
  x << "  </testsuite>\n</testsuites>\n";
  return x.str();
}

std::string Verdict(const RegressRun& run) {
  return !run.error.empty() ? "ERROR" : (run.pass ? "PASS" : "FAIL");
}

std::string Summary(const RegressResult& r) {
  std::ostringstream s;
  char line[512];
  std::snprintf(line, sizeof line, "%-32s %6s  %-6s %8s  %s\n", "scenario", "seed", "result",
                "wall s", "failed checks");
  s << line;
  for (const auto& run : r.runs) {
    std::string why = run.error;
    for (const auto& c : run.checks) {
      if (c.pass) continue;
      if (!why.empty()) why += "; ";
      why += CheckText(c);
    }
    std::snprintf(line, sizeof line, "%-32s %6llu  %-6s %8.1f  %s\n", run.scenario.c_str(),
                  static_cast<unsigned long long>(run.seed), Verdict(run).c_str(), run.wall_s,
                  why.c_str());
    s << line;
    // A sweep point's keys, under its first seed's line.
    const bool first_seed = &run == &r.runs.front() || (&run - 1)->scenario != run.scenario;
    if (!run.set.empty() && first_seed) {
      std::string keys;
      for (const std::string& kv : run.set) keys += (keys.empty() ? "" : ", ") + kv;
      s << "    " << keys << "\n";
    }
  }
  int passed = 0;
  for (const auto& run : r.runs) passed += run.pass ? 1 : 0;
  s << passed << " of " << r.runs.size() << " runs passed";
  if (r.skipped > 0) s << " (" << r.skipped << " scenarios skipped by tag)";
  s << "\n";
  return s.str();
}

std::string Html(const RegressResult& r, const fs::path& out_dir) {
  std::ostringstream h;
  h << "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">"
       "<title>uavtb regress</title><style>"
       "body{font-family:sans-serif;margin:1.5em;background:#fafafa;color:#222}"
       "table{border-collapse:collapse}td,th{border:1px solid #ccc;padding:6px;"
       "vertical-align:top;background:#fff}th{background:#eee}"
       ".PASS{color:#080;font-weight:bold}.FAIL{color:#b00;font-weight:bold}"
       ".ERROR{color:#b60;font-weight:bold}img{width:320px;display:block;margin-bottom:4px}"
       "ul{margin:0;padding-left:1.2em}</style></head><body>\n";
  int passed = 0;
  for (const auto& run : r.runs) passed += run.pass ? 1 : 0;
  h << "<h1>uavtb regress</h1><p>" << passed << " of " << r.runs.size() << " runs passed";
  if (r.skipped > 0) h << "; " << r.skipped << " scenarios skipped by tag";
  h << ". <a href=\"junit.xml\">junit.xml</a></p>\n<table><tr><th>scenario</th><th>seed</th>"
       "<th>result</th><th>checks</th><th>plots</th><th>video</th></tr>\n";
  for (const auto& run : r.runs) {
    const fs::path rel = fs::relative(run.dir, out_dir);
    h << "<tr><td>" << EscapeMarkup(run.scenario) << "<br><small>"
      << EscapeMarkup(run.file.filename().string());
    for (const std::string& kv : run.set) h << "<br>" << EscapeMarkup(kv);
    h << "</small></td><td>" << run.seed << "</td><td class=\"" << Verdict(run) << "\">"
      << Verdict(run) << "<br><small>" << FormatNumber(run.wall_s) << " s</small></td><td><ul>";
    if (!run.error.empty()) h << "<li>" << EscapeMarkup(run.error) << "</li>";
    for (const auto& c : run.checks) {
      h << "<li class=\"" << (c.pass ? "PASS" : "FAIL") << "\">" << EscapeMarkup(CheckText(c)) << "</li>";
    }
    h << "</ul><a href=\"" << EscapeMarkup((rel / "report.json").string())
      << "\">report.json</a> · <a href=\"" << EscapeMarkup((rel / "run.log").string())
      << "\">log</a></td><td>";
    for (const char* plot : {"trajectories.png", "formation_error.png", "range.png"}) {
      std::error_code ec;
      if (fs::exists(run.dir / plot, ec)) {
        h << "<img src=\"" << EscapeMarkup((rel / plot).string()) << "\" alt=\"" << plot << "\">";
      }
    }
    h << "</td><td>";
    std::error_code ec;
    for (const auto& e : fs::directory_iterator(run.dir, ec)) {
      if (e.path().extension() == ".avi") {
        h << "<a href=\"" << EscapeMarkup((rel / e.path().filename()).string()) << "\">"
          << EscapeMarkup(e.path().filename().string()) << "</a><br>";
      }
    }
    h << "</td></tr>\n";
  }
  h << "</table></body></html>\n";
  return h.str();
}

}  // namespace uavtb::workflows::regress_internal
