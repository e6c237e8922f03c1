// Child processes for the CLI: the project's Python scripts (plots, the learner's PyTorch peer) run as
// /usr/bin/python3 children, never through a shell.
#pragma once

#include <string>
#include <utility>
#include <vector>

namespace harness {

// The interpreter for the project's Python scripts: /usr/bin/python3 (Debian's, where matplotlib and
// python3-torch live), unless the environment variable PSL_PYTHON names another.
std::string PythonInterpreter();

// Runs argv (argv[0] is a path, not looked up in PATH) with `env` added to its environment and returns its exit
// status (128 + signal when killed). The child's stderr passes through; its stdout too, unless `captured` is
// given, which then receives all of it. Throws std::runtime_error when the child cannot be started.
int RunChild(const std::vector<std::string>& argv, const std::vector<std::pair<std::string, std::string>>& env = {},
             std::string* captured = nullptr);

}  // namespace harness
