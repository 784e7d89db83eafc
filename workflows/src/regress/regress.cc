#include "uavtb/workflows/regress.h"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <limits>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "uavtb/core/atomic_file.h"
#include "uavtb/scenarios/loader.h"
#include "uavtb/workflows/process_pool.h"

extern char** environ;

namespace uavtb::workflows {
namespace {

namespace fs = std::filesystem;
using Json = nlohmann::ordered_json;

struct Job {
  std::string scenario;
  fs::path file;
  std::uint64_t seed = 0;
};

std::string RunKey(const std::string& scenario, std::uint64_t seed) {
  return scenario + "/seed" + std::to_string(seed);
}

bool HasAny(const std::vector<std::string>& tags, const std::vector<std::string>& wanted) {
  return std::any_of(tags.begin(), tags.end(), [&](const std::string& t) {
    return std::find(wanted.begin(), wanted.end(), t) != wanted.end();
  });
}

// Scenario files under the paths, sorted, each validated.
StatusOr<std::vector<Job>> FindJobs(const RegressOptions& o, int* skipped) {
  std::vector<fs::path> files;
  for (const fs::path& p : o.paths) {
    std::error_code ec;
    if (fs::is_directory(p, ec)) {
      std::vector<fs::path> found;
      for (const auto& e : fs::recursive_directory_iterator(p, ec)) {
        if (e.is_regular_file() && e.path().extension() == ".yaml") found.push_back(e.path());
      }
      std::sort(found.begin(), found.end());
      files.insert(files.end(), found.begin(), found.end());
    } else if (fs::is_regular_file(p, ec)) {
      files.push_back(p);
    } else {
      return Status::Error(p.string() + ": no such file or folder");
    }
  }
  if (files.empty()) return Status::Error("no scenario files (*.yaml) under the given paths");
  std::vector<Job> jobs;
  std::map<std::string, fs::path> names;
  for (const fs::path& f : files) {
    StatusOr<Scenario> s = LoadScenarioFile(f);
    if (!s.ok()) return s.status();
    if (auto [it, fresh] = names.emplace(s->name, f); !fresh) {
      return Status::Error(f.string() + ": scenario name '" + s->name + "' is also used by " +
                           it->second.string() + " (their outputs would collide)");
    }
    if (HasAny(s->tags, o.skip_tags) || (!o.only_tags.empty() && !HasAny(s->tags, o.only_tags))) {
      ++*skipped;
      continue;
    }
    const std::vector<std::uint64_t> seeds =
        s->seeds.empty() ? std::vector<std::uint64_t>{s->seed} : s->seeds;
    for (const std::uint64_t seed : seeds) jobs.push_back({s->name, f, seed});
  }
  return jobs;
}

// Starts `uavtb run` for one job with its output in dir and its log in dir/run.log.
// In a pool child: `uavtb run` of one job, its output in <dir>/run.log.
int ExecRun(const RegressOptions& o, const Job& job, const fs::path& dir) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  const std::string log = (dir / "run.log").string();
  const int fd = ::open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  if (fd < 0) return 3;
  ::dup2(fd, 1);
  ::dup2(fd, 2);
  ::close(fd);
  std::vector<std::string> args = {o.uavtb.string(),         "run",   job.file.string(), "--seed",
                                   std::to_string(job.seed), "--out", dir.string(),      "-q"};
  if (!o.video) args.push_back("--no-video");
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  ::execv(argv[0], argv.data());
  std::fprintf(stderr, "uavtb: cannot start %s: %s\n", argv[0], std::strerror(errno));
  return 127;
}

std::string ReadText(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::string LastLines(const std::string& text, int n) {
  size_t pos = text.size();
  for (int i = 0; i <= n && pos != std::string::npos && pos > 0; ++i) {
    pos = text.rfind('\n', pos - 1);
  }
  return pos == std::string::npos ? text : text.substr(pos + 1);
}

double JsonNumber(const Json& v) {
  return v.is_number() ? v.get<double>() : std::numeric_limits<double>::quiet_NaN();
}

// Metrics and expectation checks from a finished run's report.json.
// `how`: how the child ended (ChildExit::Describe).
void ReadReport(RegressRun& run, const std::string& how) {
  const fs::path report = run.dir / "report.json";
  if (run.exit_code != 0 && run.exit_code != 1) {
    run.error = "uavtb run ended with " + how + ": " + LastLines(ReadText(run.dir / "run.log"), 3);
    return;
  }
  Json j;
  try {
    j = Json::parse(ReadText(report));
  } catch (const Json::exception& e) {
    run.error = "unreadable " + report.string() + ": " + e.what();
    return;
  }
  for (const auto& [name, value] : j["metrics"].items()) run.metrics[name] = JsonNumber(value);
  for (const auto& e : j["expectations"]) {
    RegressCheck c;
    c.metric = e["metric"].get<std::string>();
    c.kind = "expectation";
    if (e["min"].is_number()) c.min = e["min"].get<double>();
    if (e["max"].is_number()) c.max = e["max"].get<double>();
    c.value = JsonNumber(e["value"]);
    c.pass = e["verdict"] == "pass";
    run.checks.push_back(c);
  }
}

struct Baseline {
  std::map<std::string, Tolerance> tolerances;  // "default" and per metric
  Json runs = Json::object();
};

StatusOr<Baseline> LoadBaseline(const fs::path& dir, bool must_exist) {
  Baseline b;
  b.tolerances["default"] = Tolerance{};
  const fs::path file = dir / "baseline.json";
  std::error_code ec;
  if (!fs::exists(file, ec)) {
    if (must_exist)
      return Status::Error(file.string() + ": no baseline (write one with --update-baseline)");
    return b;
  }
  try {
    const Json j = Json::parse(ReadText(file));
    const Json tolerances = j.value("tolerances", Json::object());
    for (const auto& [metric, t] : tolerances.items()) {
      Tolerance tol;
      tol.abs = t.value("abs", tol.abs);
      tol.rel = t.value("rel", tol.rel);
      if (!(tol.abs >= 0) || !(tol.rel >= 0)) {
        return Status::Error(file.string() + ": key 'tolerances." + metric +
                             "': abs and rel must be >= 0");
      }
      b.tolerances[metric] = tol;
    }
    b.runs = j.value("runs", Json::object());
  } catch (const Json::exception& e) {
    return Status::Error(file.string() + ": not a baseline file: " + e.what());
  }
  return b;
}

void CompareWithBaseline(const Baseline& b, RegressRun& run) {
  const std::string key = RunKey(run.scenario, run.seed);
  if (!b.runs.contains(key)) {
    run.checks.push_back({"(baseline)", "baseline", std::nullopt, std::nullopt, 0, false});
    return;
  }
  for (const auto& [metric, base_json] : b.runs[key].items()) {
    const double base = JsonNumber(base_json);
    const auto t =
        b.tolerances.count(metric) ? b.tolerances.at(metric) : b.tolerances.at("default");
    RegressCheck c;
    c.metric = metric;
    c.kind = "baseline";
    const auto it = run.metrics.find(metric);
    c.value = it == run.metrics.end() ? std::numeric_limits<double>::quiet_NaN() : it->second;
    if (std::isnan(base)) {
      c.pass = std::isnan(c.value);
    } else {
      const double slack = t.abs + t.rel * std::abs(base);
      c.min = base - slack;
      c.max = base + slack;
      c.pass = c.value >= *c.min && c.value <= *c.max;
    }
    run.checks.push_back(c);
  }
}

Status WriteBaseline(const fs::path& dir, const Baseline& old,
                     const std::vector<RegressRun>& runs) {
  Json j;
  Json tol = Json::object();
  for (const auto& [metric, t] : old.tolerances) tol[metric] = {{"abs", t.abs}, {"rel", t.rel}};
  j["tolerances"] = tol;
  Json out = old.runs;
  for (const auto& r : runs) {
    if (!r.error.empty()) continue;
    Json m = Json::object();
    for (const auto& [name, v] : r.metrics) m[name] = std::isnan(v) ? Json(nullptr) : Json(v);
    out[RunKey(r.scenario, r.seed)] = m;
  }
  j["runs"] = out;
  std::error_code ec;
  fs::create_directories(dir, ec);
  return WriteFileAtomic(dir / "baseline.json", j.dump(2) + "\n");
}

std::string Xml(const std::string& s) {
  std::string out;
  for (const char c : s) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      case '\'':
        out += "&apos;";
        break;
      default:
        // XML 1.0 forbids most control characters.
        if (static_cast<unsigned char>(c) >= 0x20 || c == '\n' || c == '\t') out += c;
    }
  }
  return out;
}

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
    x << "    <testcase classname=\"" << Xml(run.scenario) << "\" name=\"seed" << run.seed
      << "\" file=\"" << Xml(run.file.string()) << "\" time=\"" << FormatNumber(run.wall_s)
      << "\">\n";
    if (!run.error.empty()) {
      x << "      <error message=\"" << Xml(run.error) << "\" type=\"run\"/>\n";
    }
    for (const auto& c : run.checks) {
      if (c.pass) continue;
      x << "      <failure message=\"" << Xml(CheckText(c)) << "\" type=\"" << c.kind << "\">"
        << Xml(CheckText(c)) << "</failure>\n";
    }
    x << "      <system-out>" << Xml((run.dir / "run.log").string()) << "</system-out>\n";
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
    h << "<tr><td>" << Xml(run.scenario) << "<br><small>" << Xml(run.file.filename().string())
      << "</small></td><td>" << run.seed << "</td><td class=\"" << Verdict(run) << "\">"
      << Verdict(run) << "<br><small>" << FormatNumber(run.wall_s) << " s</small></td><td><ul>";
    if (!run.error.empty()) h << "<li>" << Xml(run.error) << "</li>";
    for (const auto& c : run.checks) {
      h << "<li class=\"" << (c.pass ? "PASS" : "FAIL") << "\">" << Xml(CheckText(c)) << "</li>";
    }
    h << "</ul><a href=\"" << Xml((rel / "report.json").string())
      << "\">report.json</a> · <a href=\"" << Xml((rel / "run.log").string())
      << "\">log</a></td><td>";
    for (const char* plot : {"trajectories.png", "formation_error.png", "range.png"}) {
      std::error_code ec;
      if (fs::exists(run.dir / plot, ec)) {
        h << "<img src=\"" << Xml((rel / plot).string()) << "\" alt=\"" << plot << "\">";
      }
    }
    h << "</td><td>";
    std::error_code ec;
    for (const auto& e : fs::directory_iterator(run.dir, ec)) {
      if (e.path().extension() == ".avi") {
        h << "<a href=\"" << Xml((rel / e.path().filename()).string()) << "\">"
          << Xml(e.path().filename().string()) << "</a><br>";
      }
    }
    h << "</td></tr>\n";
  }
  h << "</table></body></html>\n";
  return h.str();
}

}  // namespace

StatusOr<RegressResult> Regress(const RegressOptions& o) {
  const auto t0 = std::chrono::steady_clock::now();
  if (o.jobs < 1) return Status::Error("-j must be >= 1");
  RegressResult result;
  StatusOr<std::vector<Job>> jobs = FindJobs(o, &result.skipped);
  if (!jobs.ok()) return jobs.status();
  std::optional<Baseline> baseline;
  if (o.baseline) {
    auto b = LoadBaseline(*o.baseline, !o.update_baseline);
    if (!b.ok()) return b.status();
    baseline = std::move(b).value();
  }

  result.runs.resize(jobs->size());
  std::vector<std::chrono::steady_clock::time_point> started(jobs->size());
  size_t done = 0;
  for (size_t i = 0; i < jobs->size(); ++i) {
    const Job& job = (*jobs)[i];
    RegressRun& run = result.runs[i];
    run.scenario = job.scenario;
    run.file = job.file;
    run.seed = job.seed;
    run.dir = o.out_dir / job.scenario / ("seed" + std::to_string(job.seed));
  }
  ProcessPoolCallbacks cb;
  cb.on_start = [&](int task) { started[task] = std::chrono::steady_clock::now(); };
  cb.child = [&](int task, int) { return ExecRun(o, (*jobs)[task], result.runs[task].dir); };
  cb.on_exit = [&](const ChildExit& e) {
    RegressRun& run = result.runs[e.task];
    run.wall_s =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - started[e.task]).count();
    run.exit_code = e.exit_code;
    ++done;
    ReadReport(run, e.Describe());
    if (baseline && !o.update_baseline && run.error.empty()) CompareWithBaseline(*baseline, run);
    run.pass = run.error.empty() && std::all_of(run.checks.begin(), run.checks.end(),
                                                [](const RegressCheck& c) { return c.pass; });
    if (o.progress) {
      std::fprintf(stderr, "[%zu/%zu] %s seed %llu: %s (%.1f s)\n", done, jobs->size(),
                   run.scenario.c_str(), static_cast<unsigned long long>(run.seed),
                   Verdict(run).c_str(), run.wall_s);
    }
    return true;
  };
  if (Status st = RunInProcesses(static_cast<int>(jobs->size()), o.jobs, cb); !st.ok()) return st;
  result.all_pass = std::all_of(result.runs.begin(), result.runs.end(),
                                [](const RegressRun& r) { return r.pass; });
  const double wall_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (Status st = WriteFileAtomic(o.out_dir / "junit.xml", JunitXml(result, wall_s)); !st.ok()) {
    return st;
  }
  if (Status st = WriteFileAtomic(o.out_dir / "summary.txt", Summary(result)); !st.ok()) return st;
  if (Status st = WriteFileAtomic(o.out_dir / "report.html", Html(result, o.out_dir)); !st.ok()) {
    return st;
  }
  if (baseline && o.update_baseline) {
    if (Status st = WriteBaseline(*o.baseline, *baseline, result.runs); !st.ok()) return st;
  }
  return result;
}

std::string RegressSummary(const RegressResult& r) { return Summary(r); }

}  // namespace uavtb::workflows
