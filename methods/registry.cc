// Every registered method, listed explicitly (static-initializer registration is dropped by the linker
// from static libraries). Add one line per method, keep the list sorted by name.
#include "methods/method.h"

#include <algorithm>

#include "methods/e2e/e2e_method.h"
#include "methods/psl/method_psl.h"
#include "methods/random/random_method.h"
#include "methods/raps/raps_method.h"
#include "methods/saycan/saycan_method.h"
#include "methods/scripted/scripted_method.h"
#include "methods/tamp/tamp_method.h"

namespace methods {

const std::vector<MethodInfo>& Methods() {
  static const std::vector<MethodInfo> methods = [] {
    std::vector<MethodInfo> all = {
        E2EMethod(),
        PslMethod(),
        RandomMethod(),
        RapsMethod(),
        SayCanMethod(),
        ScriptedMethod(),
        TampMethod(),
    };
    std::sort(all.begin(), all.end(), [](const MethodInfo& a, const MethodInfo& b) { return a.name < b.name; });
    return all;
  }();
  return methods;
}

const MethodInfo* FindMethod(const std::string& name) {
  for (const MethodInfo& m : Methods())
    if (m.name == name) return &m;
  return nullptr;
}

}  // namespace methods
