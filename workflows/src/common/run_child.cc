#include "uavtb/workflows/run_child.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>

namespace uavtb::workflows {

int ExecUavtbRun(const std::filesystem::path& uavtb, const std::filesystem::path& scenario,
                 std::uint64_t seed, const std::filesystem::path& dir,
                 const std::vector<std::string>& extra) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  const std::string log = (dir / "run.log").string();
  const int fd = ::open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  if (fd < 0) return 3;
  ::dup2(fd, 1);
  ::dup2(fd, 2);
  ::close(fd);
  std::vector<std::string> args = {uavtb.string(),       "run",   scenario.string(), "--seed",
                                   std::to_string(seed), "--out", dir.string(),      "-q"};
  args.insert(args.end(), extra.begin(), extra.end());
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  ::execv(argv[0], argv.data());
  std::fprintf(stderr, "uavtb: cannot start %s: %s\n", argv[0], std::strerror(errno));
  return 127;
}

std::string LastLines(const std::string& text, int n) {
  size_t pos = text.size();
  for (int i = 0; i <= n && pos != std::string::npos && pos > 0; ++i) {
    pos = text.rfind('\n', pos - 1);
  }
  return pos == std::string::npos ? text : text.substr(pos + 1);
}

}  // namespace uavtb::workflows
