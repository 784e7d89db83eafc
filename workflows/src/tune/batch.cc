#include "batch.h"

#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "uavtb/core/atomic_file.h"
#include "uavtb/scenarios/runner.h"
#include "uavtb/workflows/process_pool.h"

namespace uavtb::workflows::tune_batch {
namespace {

namespace fs = std::filesystem;
using Json = nlohmann::ordered_json;

// A run's metrics as "name value" lines: what a child sends back.
std::string MetricLines(const RunResult& r) {
  std::string text;
  char line[256];
  for (const auto& m : r.metrics) {
    std::snprintf(line, sizeof line, "%s %.17g\n", m.name.c_str(), m.value);
    text += line;
  }
  return text;
}

RunMetrics ParseMetricLines(const std::string& text) {
  RunMetrics out;
  std::istringstream in(text);
  std::string name, value;
  while (in >> name >> value) out[name] = value == "nan" ? NAN : std::stod(value);
  return out;
}

std::string ShellQuote(const std::string& s) {
  std::string q = "'";
  for (const char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

// Runs `command` through /bin/sh with UAVTB and UAVTB_TUNE_SPEC set; its
// exit status (-1: it did not start or was killed).
int RunShell(const std::string& command, const BatchCommand& batch) {
  int code = -1;
  ProcessPoolCallbacks cb;
  cb.child = [&](int, int) {
    ::setenv("UAVTB", batch.uavtb.c_str(), 1);
    ::setenv("UAVTB_TUNE_SPEC", batch.spec.c_str(), 1);
    ::execl("/bin/sh", "sh", "-c", command.c_str(), static_cast<char*>(nullptr));
    return 127;
  };
  cb.on_exit = [&](const ChildExit& e) {
    code = e.signaled ? -1 : e.exit_code;
    return true;
  };
  if (!RunInProcesses(1, 1, cb).ok()) return -1;
  return code;
}

std::string Describe(const BatchRun& r) {
  std::string s = "run " + std::to_string(r.run) + " (";
  for (const auto& [name, value] : r.gains) s += name + "=" + FormatNumber(value) + " ";
  return s + "seed " + std::to_string(r.seed) + ")";
}

std::string ReadText(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// The metrics of a run's report.json, or why there are none.
StatusOr<RunMetrics> ReadReport(const BatchRun& r) {
  const fs::path file = r.out_dir / "report.json";
  std::error_code ec;
  if (!fs::is_regular_file(file, ec)) {
    return Status::Internal(Describe(r) + ": no " + file.string());
  }
  try {
    const Json j = Json::parse(ReadText(file));
    if (j.at("seed").get<std::uint64_t>() != r.seed) {
      return Status::Internal(Describe(r) + ": " + file.string() + " is of seed " +
                              j.at("seed").dump());
    }
    RunMetrics m;
    for (const auto& [name, value] : j.at("metrics").items()) {
      m[name] = value.is_number() ? value.get<double>() : NAN;  // null: no samples
    }
    return m;
  } catch (const Json::exception& e) {
    return Status::Internal(Describe(r) + ": unreadable " + file.string() + ": " + e.what());
  }
}

}  // namespace

StatusOr<std::vector<RunMetrics>> RunForked(const std::vector<Scenario>& scenarios,
                                            const std::vector<std::uint64_t>& seeds, int jobs) {
  std::vector<RunMetrics> out(scenarios.size());
  std::string failure;
  ProcessPoolCallbacks cb;
  cb.child = [&](int task, int out_fd) {
    RunOptions o;
    o.write_outputs = false;
    o.seed = seeds[task];
    auto r = RunScenario(scenarios[task], o);
    if (!r.ok()) {
      std::fprintf(stderr, "uavtb: %s\n", r.status().message().c_str());
      return 3;
    }
    return WriteAll(out_fd, MetricLines(r.value())) ? 0 : 3;
  };
  cb.on_exit = [&](const ChildExit& e) {
    if (e.ok()) {
      out[e.task] = ParseMetricLines(e.output);
    } else if (failure.empty()) {
      failure = "the run of seed " + std::to_string(seeds[e.task]) + " (run " +
                std::to_string(e.task) + " of this batch) failed: " + e.Describe();
    }
    return failure.empty();
  };
  if (Status st = RunInProcesses(static_cast<int>(scenarios.size()), jobs, cb); !st.ok()) {
    return st;
  }
  if (!failure.empty()) return Status::Internal(failure);
  return out;
}

StatusOr<std::vector<RunMetrics>> RunThroughCommand(const BatchCommand& batch,
                                                    const std::vector<BatchRun>& runs) {
  std::string lines;
  for (const BatchRun& r : runs) {
    Json gains = Json::object();
    for (const auto& [name, value] : r.gains) gains[name] = value;
    const Json line = {
        {"run", r.run}, {"gains", gains}, {"seed", r.seed}, {"out", r.out_dir.string()}};
    lines += line.dump() + "\n";
    // A report left by an earlier tune in the same folder must not pass for this run's.
    std::error_code ec;
    fs::remove_all(r.out_dir, ec);
    if (ec) return Status::Internal("cannot clear " + r.out_dir.string() + ": " + ec.message());
  }
  if (Status st = WriteFileAtomic(batch.file, lines); !st.ok()) {
    return Status::Internal(st.message());
  }

  const std::string command = batch.command + " " + ShellQuote(batch.file.string());
  const int code = RunShell(command, batch);
  std::vector<RunMetrics> out;
  std::vector<std::string> missing;
  for (const BatchRun& r : runs) {
    StatusOr<RunMetrics> m = ReadReport(r);
    if (m.ok()) {
      out.push_back(std::move(m.value()));
    } else {
      missing.push_back(m.status().message());
    }
  }
  if (code == 0 && missing.empty()) return out;
  std::string message =
      "batch command `" + command + "` " +
      (code == 0 ? std::string("succeeded") : "exited with " + std::to_string(code));
  if (!missing.empty()) {
    message += "; " + std::to_string(missing.size()) + " of " + std::to_string(runs.size()) +
               " runs have no report: " + missing.front();
    if (missing.size() > 1) message += " (and " + std::to_string(missing.size() - 1) + " more)";
  }
  return Status::Internal(message);
}

StatusOr<BatchRun> ReadBatchLine(const fs::path& file, int task) {
  std::ifstream in(file);
  if (!in) return Status::Error("batch file " + file.string() + " not found");
  std::string text;
  int count = 0;
  for (std::string line; std::getline(in, line); ++count) {
    if (count == task) text = line;
  }
  if (task < 0 || task >= count) {
    return Status::Error(file.string() + " has " + std::to_string(count) + " runs (tasks 0-" +
                         std::to_string(count - 1) + "), no task " + std::to_string(task));
  }
  const std::string where = file.string() + ":" + std::to_string(task + 1) + ": ";
  try {
    const Json j = Json::parse(text);
    BatchRun r;
    r.run = j.at("run").get<int>();
    for (const auto& [name, value] : j.at("gains").items()) {
      r.gains.emplace_back(name, value.get<double>());
    }
    r.seed = j.at("seed").get<std::uint64_t>();
    r.out_dir = j.at("out").get<std::string>();
    return r;
  } catch (const Json::exception& e) {
    return Status::Error(where + "not a batch line (run, gains, seed, out): " + e.what());
  }
}

}  // namespace uavtb::workflows::tune_batch
