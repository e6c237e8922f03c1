#include "tests/psl/plan_fixtures.h"

#include <nlohmann/json.hpp>

#include <fstream>
#include <stdexcept>

#include "envs/registry.h"
#include "methods/llm/response_store.h"
#include "methods/method.h"

namespace methods::psl::testing {

envs::TaskInfo Task(const std::string& name) { return envs::MakeEnv(name)->task(); }

harness::ParamSet PslDefaults(PlanChoice plan) {
  harness::ParamSet p;
  for (const harness::ParamSpec& s : FindMethod("psl")->params) p.Set(s.name, s.default_value);
  p.Set("psl.plan", std::string(harness::NameOf(kPlanChoiceNames, plan)));
  return p;
}

std::filesystem::path EditedStore(const std::string& name, const std::string& task, const std::string& from,
                                  const std::string& to) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / ("psl_plan_test_" + name);
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir / "gpt-4");
  std::ifstream in(llm::DefaultStoreDir() / "gpt-4" / (task + ".json"));
  nlohmann::json entry = nlohmann::json::parse(in);
  std::string answer = entry.at("response").get<std::string>();
  const size_t at = answer.find(from);
  if (at == std::string::npos) throw std::logic_error("EditedStore: '" + from + "' is not in the answer of " + task);
  answer.replace(at, from.size(), to);
  entry["response"] = answer;
  std::ofstream(dir / "gpt-4" / (task + ".json")) << entry.dump(2);
  return dir;
}

}  // namespace methods::psl::testing
