// Runs the uavtb command line (UAVTB_CLI) and captures its output and exit code.
#pragma once

#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace uavtb::testing {

struct CliResult {
  int exit_code = -1;
  std::string output;
};

inline CliResult RunCli(const std::string& args) {
  const std::string cmd = std::string(UAVTB_CLI) + " " + args + " 2>&1";
  CliResult r;
  FILE* pipe = popen(cmd.c_str(), "r");
  if (!pipe) return r;
  std::array<char, 512> buf{};
  while (fgets(buf.data(), buf.size(), pipe)) r.output += buf.data();
  const int status = pclose(pipe);
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

inline std::string ReadText(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// `text` without surrounding quotes (a JSON string's dump) and whitespace.
inline std::string Trim(std::string text) {
  while (!text.empty() && (text.back() == '"' || text.back() == ' ')) text.pop_back();
  while (!text.empty() && (text.front() == '"' || text.front() == ' ')) text.erase(0, 1);
  return text;
}

}  // namespace uavtb::testing
