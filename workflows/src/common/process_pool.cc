#include "uavtb/workflows/process_pool.h"

#include <fcntl.h>
#include <poll.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <map>
#include <vector>

namespace uavtb::workflows {

std::string ChildExit::Describe() const {
  if (!signaled) return "exit status " + std::to_string(exit_code);
  const int sig = exit_code - 128;
  const char* name = sigabbrev_np(sig);
  return "killed by signal " + std::to_string(sig) +
         (name ? std::string(" (SIG") + name + ")" : std::string());
}

bool WriteAll(int fd, std::string_view bytes) {
  while (!bytes.empty()) {
    const ssize_t n = ::write(fd, bytes.data(), bytes.size());
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return false;
    bytes.remove_prefix(static_cast<size_t>(n));
  }
  return true;
}

namespace {

struct Running {
  int task;
  int fd;  // read end; -1 once at end of file
  std::string output;
};

// Reads what is available on `r.fd` (non-blocking); false when nothing is
// there now. Closes it at end of file.
bool Drain(Running& r, const ProcessPoolCallbacks& cb) {
  char buf[4096];
  const ssize_t n = ::read(r.fd, buf, sizeof buf);
  if (n < 0 && (errno == EINTR || errno == EAGAIN || errno == EWOULDBLOCK)) return errno == EINTR;
  if (n <= 0) {
    ::close(r.fd);
    r.fd = -1;
    return false;
  }
  r.output.append(buf, static_cast<size_t>(n));
  if (cb.on_data) cb.on_data(r.task, std::string_view(buf, static_cast<size_t>(n)));
  return true;
}

ChildExit Ended(Running& r, int status) {
  ChildExit e;
  e.task = r.task;
  e.signaled = WIFSIGNALED(status);
  e.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  e.output = std::move(r.output);
  return e;
}

}  // namespace

Status RunInProcesses(int tasks, int jobs, const ProcessPoolCallbacks& cb) {
  if (jobs < 1) return Status::Error("the number of processes must be >= 1");
  std::map<pid_t, Running> running;
  int next = 0;
  bool starting = true;
  while ((starting && next < tasks) || !running.empty()) {
    while (starting && next < tasks && static_cast<int>(running.size()) < jobs) {
      if (cb.on_start) cb.on_start(next);
      int fds[2];
      if (::pipe(fds) != 0) return Status::Internal("pipe failed: " + std::string(strerror(errno)));
      std::fflush(nullptr);
      const pid_t pid = ::fork();
      if (pid < 0) {
        ::close(fds[0]);
        ::close(fds[1]);
        return Status::Internal("fork failed: " + std::string(strerror(errno)));
      }
      if (pid == 0) {
        ::close(fds[0]);
        for (auto& [other, r] : running) {
          if (r.fd >= 0) ::close(r.fd);
        }
        const int code = cb.child(next, fds[1]);
        std::fflush(nullptr);
        ::_exit(code);
      }
      ::close(fds[1]);
      ::fcntl(fds[0], F_SETFL, ::fcntl(fds[0], F_GETFL) | O_NONBLOCK);
      running[pid] = Running{next++, fds[0], {}};
    }
    // Read from every open pipe until one closes or data arrives, then reap
    // whoever ended. A child that ended with its pipe still held open by a
    // grandchild is reaped too: waitpid, not the pipe, decides.
    std::vector<pollfd> polls;
    for (auto& [pid, r] : running) {
      if (r.fd >= 0) polls.push_back({r.fd, POLLIN, 0});
    }
    if (!polls.empty() && ::poll(polls.data(), polls.size(), 100) > 0) {
      for (auto& [pid, r] : running) {
        for (const pollfd& p : polls) {
          if (p.fd == r.fd && (p.revents & (POLLIN | POLLHUP | POLLERR))) Drain(r, cb);
        }
      }
    } else if (polls.empty()) {
      ::usleep(10000);
    }
    for (auto it = running.begin(); it != running.end();) {
      int status = 0;
      const pid_t done = ::waitpid(it->first, &status, WNOHANG);
      if (done == 0) {
        ++it;
        continue;
      }
      Running& r = it->second;
      if (done < 0) return Status::Internal("waitpid failed: " + std::string(strerror(errno)));
      // The rest of what it wrote is in the pipe now; a grandchild that
      // still holds the pipe open is not waited for.
      while (r.fd >= 0 && Drain(r, cb)) {
      }
      if (r.fd >= 0) ::close(r.fd);
      const ChildExit e = Ended(r, status);
      it = running.erase(it);
      if (!cb.on_exit(e)) starting = false;
    }
  }
  return Status::Ok();
}

}  // namespace uavtb::workflows
