// `uavtb eval-leader`: the query plan (which images, which levels), the
// processes that evaluate it, and the entry point (leader_db.h).

#include <chrono>
#include <cstdio>
#include <cstring>
#include <opencv2/core/utility.hpp>
#include <string>
#include <vector>

#include "eval_internal.h"
#include "uavtb/core/rng.h"
#include "uavtb/workflows/process_pool.h"

namespace uavtb::workflows {
namespace leader_eval {
namespace {

using leader_internal::ProgressBar;

// The set's images for every test: a random permutation of the database,
// repeated when more queries than images are asked (Database-3 has 175), so
// every image is drawn once before any is drawn twice.
std::vector<int> DrawImages(std::uint64_t seed, const std::string& set, int views, int n) {
  Rng rng(seed, "leader_eval.images", set);
  std::vector<int> out;
  while (static_cast<int>(out.size()) < n) {
    std::vector<int> perm(views);
    for (int i = 0; i < views; ++i) perm[i] = i;
    for (int i = views - 1; i > 0; --i) std::swap(perm[i], perm[rng.UniformInt(0, i)]);
    out.insert(out.end(), perm.begin(), perm.end());
  }
  out.resize(n);
  return out;
}

void PlanSet(const LeaderEvalOptions& o, const EvalContext& c, int set,
             std::vector<Query>* queries) {
  const int db = c.labels(set).database;
  const std::string name = "db" + std::to_string(db);
  const std::vector<int> images =
      DrawImages(o.seed, name, static_cast<int>(c.labels(set).views.size()), o.images);
  for (int t = 0; t < kTestCount; ++t) {
    const std::vector<Level> levels = Levels(t);
    Rng rng(o.seed, "leader_eval.levels", name + "/" + LeaderTestNames()[t]);
    for (int i = 0; i < o.images; ++i) {
      const Level level = levels[rng.UniformInt(0, static_cast<std::int64_t>(levels.size()) - 1)];
      queries->push_back({set, t, i, images[i], level});
    }
  }
}

// One record on the pipe: the query's position and its numbers. Well under
// PIPE_BUF, so the children's writes never interleave.
struct Wire {
  std::int32_t query;
  double values[kRecordWidth];
};

// Child k evaluates queries k, k + jobs, ... and sends each record.
int ChildMain(const EvalContext& c, const std::vector<Query>& queries, int child, int jobs,
              int fd) {
  for (size_t i = child; i < queries.size(); i += jobs) {
    auto r = c.Evaluate(queries[i]);
    if (!r.ok()) {
      std::fprintf(stderr, "uavtb: %s\n", r.status().message().c_str());
      return 3;
    }
    Wire w{static_cast<std::int32_t>(i), {}};
    std::memcpy(w.values, r->data(), sizeof w.values);
    if (!WriteAll(fd, std::string_view(reinterpret_cast<const char*>(&w), sizeof w))) return 3;
  }
  return 0;
}

// Query i goes to process i mod jobs; the records come back by position, so
// the result is the same for every -j.
Status EvaluateInProcesses(const EvalContext& c, const std::vector<Query>& queries, int jobs,
                           std::vector<std::vector<double>>* records, ProgressBar& progress) {
  size_t received = 0;
  std::string failure;
  std::vector<size_t> bytes(static_cast<size_t>(jobs), 0);
  ProcessPoolCallbacks cb;
  cb.child = [&](int k, int fd) { return ChildMain(c, queries, k, jobs, fd); };
  cb.on_data = [&](int k, std::string_view data) {
    const size_t before = bytes[k] / sizeof(Wire);
    bytes[k] += data.size();
    progress.Add(static_cast<double>(bytes[k] / sizeof(Wire) - before));
  };
  cb.on_exit = [&](const ChildExit& e) {
    for (size_t at = 0; at + sizeof(Wire) <= e.output.size(); at += sizeof(Wire)) {
      Wire w{};
      std::memcpy(&w, e.output.data() + at, sizeof w);
      if (w.query < 0 || static_cast<size_t>(w.query) >= queries.size()) break;
      (*records)[w.query].assign(w.values, w.values + kRecordWidth);
      ++received;
    }
    if (!e.ok() && failure.empty())
      failure = "eval-leader process " + std::to_string(e.task) + " failed (" + e.Describe() + ")";
    return true;
  };
  if (Status st = RunInProcesses(jobs, jobs, cb); !st.ok()) return st;
  if (!failure.empty() || received != queries.size()) {
    return Status::Internal(
        (failure.empty() ? std::string("an eval-leader process failed") : failure) + " (" +
        std::to_string(received) + " of " + std::to_string(queries.size()) + " queries returned)");
  }
  return Status::Ok();
}

}  // namespace

std::vector<Level> Levels(int test) {
  std::vector<Level> out;
  switch (test) {
    case kScale:
      for (int k = 1; k <= 15; ++k) out.push_back({k / 10.0, 0});
      break;
    case kGaussian:
    case kSpeckle:
      for (int k = 1; k <= 20; ++k) out.push_back({k / 100.0, 0});
      break;
    case kPoisson:
      out.push_back({});
      break;
    case kBlur:
      for (int len = 1; len <= 21; len += 2) {
        for (int theta = 1; theta <= 21; theta += 5) out.push_back({double(len), double(theta)});
      }
      break;
    default:
      for (int k = 1; k <= 10; ++k) out.push_back({k * 0.05, 0});
  }
  return out;
}

std::string LevelText(int test, const Level& l) {
  switch (test) {
    case kScale:
      return FormatNumber(l.a);
    case kGaussian:
    case kSpeckle:
      return "variance " + FormatNumber(l.a);
    case kPoisson:
      return "-";
    case kBlur:
      return "LEN " + FormatNumber(l.a) + " THETA " + FormatNumber(l.b);
    default:
      return FormatNumber(l.a * 100) + " %";
  }
}

}  // namespace leader_eval

const std::vector<std::string>& LeaderTestNames() {
  static const std::vector<std::string> kNames = {"scale",   "gaussian", "poisson",
                                                  "speckle", "blur",     "occlusion"};
  return kNames;
}

Status LeaderEvalOptions::Validate() const {
  if (data_dir.empty()) return Status::Error("--data: the folder uavtb leader-db wrote is needed");
  if (out_dir.empty()) return Status::Error("--out: an output folder is needed");
  if (db != 1 && db != 2) return Status::Error("--db must be 1 or 2, got " + std::to_string(db));
  if (images < 1 || images > 100000) {
    return Status::Error("--images must be 1 to 100000, got " + std::to_string(images));
  }
  if (asift_images < -1) {
    return Status::Error("--asift-images must be -1 (all) or more, got " +
                         std::to_string(asift_images));
  }
  if (!(range_prior >= 0.1 && range_prior <= 10)) {
    return Status::Error("--range-prior must be 0.1 to 10, got " + FormatNumber(range_prior));
  }
  if (jobs < 1 || jobs > 256) {
    return Status::Error("--jobs must be 1 to 256, got " + std::to_string(jobs));
  }
  return Status::Ok();
}

StatusOr<LeaderEvalResult> RunLeaderEval(const LeaderEvalOptions& o) {
  using namespace leader_eval;
  if (Status st = o.Validate(); !st.ok()) return st;
  const auto start = std::chrono::steady_clock::now();
  // Child processes are forked after the databases are built: keep OpenCV's
  // thread pool from starting, since its threads would not survive the fork.
  if (o.jobs > 1) cv::setNumThreads(1);
  auto context = EvalContext::Load(o);
  if (!context.ok()) return context.status();
  const EvalContext& c = *context.value();
  std::vector<Query> queries;
  if (c.identification()) PlanSet(o, c, kIdentification, &queries);
  PlanSet(o, c, kPose, &queries);

  std::vector<std::vector<double>> records(queries.size());
  ProgressBar progress(o.progress, static_cast<long>(queries.size()), "queries");
  if (o.jobs == 1) {
    for (size_t i = 0; i < queries.size(); ++i) {
      auto r = c.Evaluate(queries[i]);
      if (!r.ok()) {
        progress.Done();
        return r.status();
      }
      records[i] = std::move(r).value();
      progress.Add();
    }
  } else if (Status st = EvaluateInProcesses(c, queries, o.jobs, &records, progress); !st.ok()) {
    progress.Done();
    return st;
  }
  progress.Done();

  LeaderEvalResult result;
  result.queries = static_cast<int>(queries.size());
  if (Status st = WriteEvalOutputs(o, c, queries, records, &result); !st.ok()) return st;
  result.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

}  // namespace uavtb::workflows
