// Runs independent tasks in forked child processes, at most `jobs` at a time
// (docs/design.md, Workflows: processes, not threads). Every workflow that
// runs several simulations or evaluations at once goes through this one
// pool: regress (children exec `uavtb run`), datagen (a child per sequence),
// tune (a child per gains and seed), eval-leader (a child per share of the
// queries) and sweep.
//
// A child runs `child(task, out_fd)` and exits with its return value; what
// it writes to `out_fd` reaches the parent: as it arrives through `on_data`
// (progress) and whole in `ChildExit::output` when the child has ended. The
// parent learns how every child ended, in the order they end; a child that
// was killed or crashed is reported as such ("killed by signal 11 (SIGSEGV)").
// Tasks start in index order. Fork before the parent has rendered anything:
// llvmpipe's worker threads do not survive fork.
#pragma once

#include <functional>
#include <string>
#include <string_view>

#include "uavtb/core/status.h"

namespace uavtb::workflows {

struct ChildExit {
  int task = -1;
  // The child's exit status; for a child ended by a signal, 128 + the signal.
  int exit_code = 0;
  bool signaled = false;
  std::string output;  // everything the child wrote to its out_fd
  bool ok() const { return !signaled && exit_code == 0; }
  // "exit status 3", "killed by signal 9 (SIGKILL)".
  std::string Describe() const;
};

struct ProcessPoolCallbacks {
  // In the child: the task's work. The return value is the exit status.
  // The child ends with _exit after it, so nothing of the parent's (atexit
  // handlers, buffered output) runs twice.
  std::function<int(int task, int out_fd)> child;
  // In the parent, when a child has ended (whatever the reason). Returning
  // false starts no further tasks; the running ones are still waited for.
  std::function<bool(const ChildExit&)> on_exit;
  // In the parent, bytes of a running child as they arrive (optional).
  std::function<void(int task, std::string_view bytes)> on_data;
  // In the parent, just before task `task` is forked (optional).
  std::function<void(int task)> on_start;
};

// Runs tasks 0 .. tasks-1, at most `jobs` at a time. Errors: fork or pipe
// failures (Internal). How a task ended is not an error of the pool: that
// goes to on_exit.
Status RunInProcesses(int tasks, int jobs, const ProcessPoolCallbacks& callbacks);

// Writes all of `bytes` to `fd`, retrying short writes; false on failure.
bool WriteAll(int fd, std::string_view bytes);

}  // namespace uavtb::workflows
