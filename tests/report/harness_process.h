// Runs the real psl-harness binary (PSL_HARNESS_BIN, set by tests/report/CMakeLists.txt) as a child process, for
// the tests that check a subcommand end to end: exit code, stdout and stderr.
#pragma once

#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace test_report {

inline std::string ReadFile(const std::filesystem::path& path) {
  std::stringstream s;
  s << std::ifstream(path, std::ios::binary).rdbuf();
  return s.str();
}

// Returns the exit code (128 + signal when killed); `scratch` holds the captured streams.
inline int RunHarness(const std::vector<std::string>& args, const std::filesystem::path& scratch, std::string* out,
                      std::string* err) {
  const std::filesystem::path out_file = scratch / "stdout.txt", err_file = scratch / "stderr.txt";
  const pid_t pid = fork();
  if (pid == 0) {
    const int o = open(out_file.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    const int e = open(err_file.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    dup2(o, STDOUT_FILENO);
    dup2(e, STDERR_FILENO);
    std::vector<std::string> argv = {PSL_HARNESS_BIN};
    argv.insert(argv.end(), args.begin(), args.end());
    std::vector<char*> raw;
    for (std::string& a : argv) raw.push_back(a.data());
    raw.push_back(nullptr);
    execv(raw[0], raw.data());
    _exit(127);
  }
  int status = 0;
  waitpid(pid, &status, 0);
  *out = ReadFile(out_file);
  *err = ReadFile(err_file);
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

}  // namespace test_report
