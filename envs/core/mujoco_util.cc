#include "envs/core/mujoco_util.h"

#include <fmt/format.h>
#include <mujoco/mujoco.h>

#include <algorithm>
#include <atomic>
#include <cstdio>
#include <mutex>
#include <stdexcept>

namespace envs {
namespace {

std::atomic<long> g_warning_count{0};

void OnMujocoError(const char* msg) { throw std::runtime_error(fmt::format("MuJoCo error: {}", msg)); }

void OnMujocoWarning(const char* msg) {
  // Print the first few only: an unstable episode can warn every substep.
  if (g_warning_count.fetch_add(1) < 20) std::fprintf(stderr, "MuJoCo warning: %s\n", msg);
}

}  // namespace

void InstallMujocoHandlers() {
  static std::once_flag once;
  std::call_once(once, [] {
    mju_user_error = OnMujocoError;
    mju_user_warning = OnMujocoWarning;
  });
}

long MujocoWarningCount() { return g_warning_count.load(); }

void ModelDeleter::operator()(mjModel* m) const { mj_deleteModel(m); }
void DataDeleter::operator()(mjData* d) const { mj_deleteData(d); }

ModelPtr CompileMjcf(const std::string& xml, const std::string& what) {
  InstallMujocoHandlers();
  // MuJoCo 2.2.2 has no string loader that resolves includes; the VFS keeps this free of temp files.
  // (mjVFS is about 2 MB: keep it off the stack.)
  auto vfs = std::make_unique<mjVFS>();
  mj_defaultVFS(vfs.get());
  const std::string file = "model.xml";
  if (mj_makeEmptyFileVFS(vfs.get(), file.c_str(), static_cast<int>(xml.size())) != 0) {
    mj_deleteVFS(vfs.get());
    throw std::runtime_error(fmt::format("{}: cannot allocate MuJoCo VFS for the model", what));
  }
  const int index = mj_findFileVFS(vfs.get(), file.c_str());
  std::copy(xml.begin(), xml.end(), static_cast<char*>(vfs->filedata[index]));
  char error[1024] = {0};
  mjModel* m = mj_loadXML(file.c_str(), vfs.get(), error, sizeof(error));
  mj_deleteVFS(vfs.get());
  if (m == nullptr) throw std::runtime_error(fmt::format("{}: MJCF compile failed: {}", what, error));
  return ModelPtr(m);
}

int RequireId(const mjModel* m, int type, const std::string& name) {
  const int id = mj_name2id(m, type, name.c_str());
  if (id < 0) {
    throw std::invalid_argument(
        fmt::format("model has no {} named '{}'", mju_type2Str(type), name));
  }
  return id;
}

}  // namespace envs
