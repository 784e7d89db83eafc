// A scenario run as a child process of its own (`uavtb run`), what regress
// and sweep start in the process pool: a crash or a MuJoCo error in one run
// is that run's, not the suite's.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace uavtb::workflows {

// In a process-pool child: replaces the process with
//   UAVTB run SCENARIO --seed SEED --out DIR -q EXTRA...
// with stdout and stderr in DIR/run.log (DIR is made). Returns only when the
// exec failed: 127, with the reason in the log.
int ExecUavtbRun(const std::filesystem::path& uavtb, const std::filesystem::path& scenario,
                 std::uint64_t seed, const std::filesystem::path& dir,
                 const std::vector<std::string>& extra);

// The last `n` lines of `text` (a run's log, for messages).
std::string LastLines(const std::string& text, int n);

}  // namespace uavtb::workflows
