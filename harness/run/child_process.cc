#include "harness/run/child_process.h"

#include <fmt/format.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <stdexcept>

namespace harness {

std::string PythonInterpreter() {
  const char* env = std::getenv("PSL_PYTHON");
  return env && *env ? env : "/usr/bin/python3";
}

int RunChild(const std::vector<std::string>& argv, const std::vector<std::pair<std::string, std::string>>& env,
             std::string* captured) {
  if (argv.empty()) throw std::logic_error("RunChild: empty argv");
  int pipe_fd[2] = {-1, -1};
  if (captured && pipe(pipe_fd) != 0) throw std::runtime_error("RunChild: pipe failed");
  std::fflush(stdout);
  const pid_t pid = fork();
  if (pid < 0) throw std::runtime_error(fmt::format("RunChild: fork failed for {}", argv[0]));
  if (pid == 0) {
    for (const auto& [k, v] : env) setenv(k.c_str(), v.c_str(), 1);
    if (captured) {
      dup2(pipe_fd[1], STDOUT_FILENO);
      close(pipe_fd[0]);
      close(pipe_fd[1]);
    }
    std::vector<char*> cargv;
    for (const std::string& a : argv) cargv.push_back(const_cast<char*>(a.c_str()));
    cargv.push_back(nullptr);
    execv(cargv[0], cargv.data());
    std::fprintf(stderr, "cannot run %s\n", cargv[0]);
    _exit(127);
  }
  if (captured) {
    close(pipe_fd[1]);
    captured->clear();
    char buf[4096];
    for (ssize_t n; (n = read(pipe_fd[0], buf, sizeof buf)) != 0;) {
      if (n < 0 && errno == EINTR) continue;
      if (n < 0) break;
      captured->append(buf, static_cast<size_t>(n));
    }
    close(pipe_fd[0]);
  }
  int status = 0;
  while (waitpid(pid, &status, 0) < 0)
    if (errno != EINTR) throw std::runtime_error(fmt::format("RunChild: waitpid failed for {}", argv[0]));
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

}  // namespace harness
