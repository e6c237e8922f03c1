// MuJoCo plumbing shared by envs/core: global error/warning handlers, compiling MJCF from a string, name lookups.
#pragma once

#include <memory>
#include <string>

struct mjModel_;
struct mjData_;
typedef struct mjModel_ mjModel;
typedef struct mjData_ mjData;

namespace envs {

// Installs mju_user_error (throws std::runtime_error "MuJoCo error: ...") and mju_user_warning (counts and
// prints to stderr) once per process, so MuJoCo never waits on stdin. Idempotent and thread-safe.
void InstallMujocoHandlers();
// Process-wide count of MuJoCo warnings reported through mju_user_warning since start.
long MujocoWarningCount();

struct ModelDeleter {
  void operator()(mjModel* m) const;
};
struct DataDeleter {
  void operator()(mjData* d) const;
};
using ModelPtr = std::unique_ptr<mjModel, ModelDeleter>;
using DataPtr = std::unique_ptr<mjData, DataDeleter>;

// Compiles a complete MJCF document. Throws std::runtime_error with MuJoCo's message and `what` (e.g. the task).
ModelPtr CompileMjcf(const std::string& xml, const std::string& what);
// MuJoCo id of a named object of type `type` (mjtObj); throws std::invalid_argument naming it when absent.
int RequireId(const mjModel* m, int type, const std::string& name);

}  // namespace envs
