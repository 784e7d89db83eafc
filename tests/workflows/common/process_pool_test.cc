#include "uavtb/workflows/process_pool.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <csignal>
#include <map>
#include <set>
#include <string>

namespace uavtb::workflows {
namespace {

TEST(ProcessPoolTest, EveryTaskRunsOnceAndItsOutputComesBackWhole) {
  // 200 kB per task: more than a pipe holds, so the parent must read while
  // the child writes.
  const int kTasks = 7;
  std::map<int, ChildExit> exits;
  std::map<int, size_t> streamed;
  ProcessPoolCallbacks cb;
  cb.child = [](int task, int fd) {
    const std::string block(200000, static_cast<char>('a' + task));
    return WriteAll(fd, block) ? task % 3 : 99;
  };
  cb.on_data = [&](int task, std::string_view bytes) { streamed[task] += bytes.size(); };
  cb.on_exit = [&](const ChildExit& e) {
    EXPECT_TRUE(exits.emplace(e.task, e).second) << "task " << e.task << " reported twice";
    return true;
  };
  ASSERT_TRUE(RunInProcesses(kTasks, 3, cb).ok());
  ASSERT_EQ(exits.size(), static_cast<size_t>(kTasks));
  for (const auto& [task, e] : exits) {
    EXPECT_EQ(e.exit_code, task % 3);
    EXPECT_FALSE(e.signaled);
    EXPECT_EQ(e.ok(), task % 3 == 0);
    EXPECT_EQ(e.output, std::string(200000, static_cast<char>('a' + task)));
    EXPECT_EQ(streamed[task], 200000u);
  }
}

TEST(ProcessPoolTest, AChildKilledByASignalIsReportedAsSuch) {
  ChildExit seen;
  ProcessPoolCallbacks cb;
  cb.child = [](int, int fd) {
    (void)WriteAll(fd, "partial");
    ::raise(SIGKILL);
    return 0;
  };
  cb.on_exit = [&](const ChildExit& e) {
    seen = e;
    return true;
  };
  ASSERT_TRUE(RunInProcesses(1, 1, cb).ok());
  EXPECT_TRUE(seen.signaled);
  EXPECT_FALSE(seen.ok());
  EXPECT_EQ(seen.exit_code, 128 + SIGKILL);
  EXPECT_EQ(seen.Describe(), "killed by signal 9 (SIGKILL)");
  EXPECT_EQ(seen.output, "partial");
}

TEST(ProcessPoolTest, ExitStatusesAreDescribed) {
  ChildExit e;
  e.exit_code = 3;
  EXPECT_EQ(e.Describe(), "exit status 3");
  e.exit_code = 128 + SIGSEGV;
  e.signaled = true;
  EXPECT_EQ(e.Describe(), "killed by signal 11 (SIGSEGV)");
}

TEST(ProcessPoolTest, ReturningFalseStartsNoFurtherTasks) {
  // One at a time: task 0 fails, so tasks 1.. never start.
  std::set<int> ended;
  ProcessPoolCallbacks cb;
  cb.child = [](int task, int) { return task == 0 ? 2 : 0; };
  cb.on_exit = [&](const ChildExit& e) {
    ended.insert(e.task);
    return e.ok();
  };
  ASSERT_TRUE(RunInProcesses(5, 1, cb).ok());
  EXPECT_EQ(ended, std::set<int>({0}));
}

TEST(ProcessPoolTest, TasksStartInIndexOrder) {
  std::vector<int> started;
  ProcessPoolCallbacks cb;
  cb.on_start = [&](int task) { started.push_back(task); };
  cb.child = [](int, int) { return 0; };
  cb.on_exit = [](const ChildExit&) { return true; };
  ASSERT_TRUE(RunInProcesses(6, 2, cb).ok());
  EXPECT_EQ(started, std::vector<int>({0, 1, 2, 3, 4, 5}));
}

TEST(ProcessPoolTest, ZeroProcessesIsAnError) {
  ProcessPoolCallbacks cb;
  cb.child = [](int, int) { return 0; };
  cb.on_exit = [](const ChildExit&) { return true; };
  const Status st = RunInProcesses(1, 0, cb);
  EXPECT_FALSE(st.ok());
  EXPECT_FALSE(st.internal());
}

}  // namespace
}  // namespace uavtb::workflows
