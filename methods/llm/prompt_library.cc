#include "methods/llm/prompt_library.h"

#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

#include <fstream>
#include <sstream>
#include <stdexcept>

namespace llm {
namespace {

// A template file's text without the trailing newline an editor adds (it would change every prompt's key).
std::string ReadTemplate(const std::filesystem::path& path) {
  std::ifstream in(path);
  if (!in) throw std::logic_error(fmt::format("prompt template {} cannot be read", path.string()));
  std::stringstream buffer;
  buffer << in.rdbuf();
  std::string text = buffer.str();
  while (!text.empty() && (text.back() == '\n' || text.back() == '\r' || text.back() == ' ')) text.pop_back();
  return text;
}

YAML::Node LoadYaml(const std::filesystem::path& path) {
  try {
    return YAML::LoadFile(path.string());
  } catch (const YAML::Exception& e) {
    throw std::logic_error(fmt::format("{}: {}", path.string(), e.what()));
  }
}

std::string Field(const YAML::Node& node, const char* key, const std::filesystem::path& path, size_t index) {
  if (!node[key] || !node[key].IsScalar()) {
    throw std::logic_error(fmt::format("{}: task #{} has no '{}' string", path.string(), index, key));
  }
  return node[key].as<std::string>();
}

PaperTask ParseTask(const YAML::Node& node, const std::filesystem::path& path, size_t index) {
  PaperTask t{Field(node, "name", path, index), Field(node, "paper_name", path, index),
              Field(node, "suite", path, index), Field(node, "description", path, index), {}};
  const YAML::Node plan = node["plan"];
  if (!plan || !plan.IsSequence() || plan.size() == 0) {
    throw std::logic_error(fmt::format("{}: task {} needs a non-empty 'plan' list", path.string(), t.name));
  }
  for (const auto& step : plan) {
    if (!step.IsSequence() || step.size() != 2) {
      throw std::logic_error(fmt::format("{}: task {}: each plan step is [region, condition]", path.string(), t.name));
    }
    t.plan.emplace_back(step[0].as<std::string>(), step[1].as<std::string>());
  }
  return t;
}

}  // namespace

std::filesystem::path DefaultPromptsDir() { return std::filesystem::path(PSL_SOURCE_DIR) / "prompts"; }

PromptLibrary::PromptLibrary(const std::filesystem::path& dir) : dir_(dir) {
  psl_template_ = ReadTemplate(dir / "psl_prompt.txt");
  saycan_template_ = ReadTemplate(dir / "saycan_prompt.txt");

  const YAML::Node tasks = LoadYaml(dir / "tasks.yaml")["tasks"];
  if (!tasks || !tasks.IsSequence()) throw std::logic_error((dir / "tasks.yaml").string() + ": no 'tasks' list");
  for (size_t i = 0; i < tasks.size(); ++i) tasks_.push_back(ParseTask(tasks[i], dir / "tasks.yaml", i));

  for (const auto& suite : LoadYaml(dir / "saycan_skills.yaml")) {
    skills_[suite.first.as<std::string>()] = suite.second.as<std::vector<std::string>>();
  }
  const YAML::Node groups = LoadYaml(dir / "synonyms.yaml")["groups"];
  if (!groups || !groups.IsSequence()) throw std::logic_error((dir / "synonyms.yaml").string() + ": no 'groups' list");
  for (const auto& group : groups) {
    const auto words = group.as<std::vector<std::string>>();
    for (const auto& word : words) synonyms_.emplace(word, words.front());
  }
}

std::string PromptLibrary::PslPrompt(const std::string& description) const {
  return FillTemplate(psl_template_, {{"description", description}});
}

std::string PromptLibrary::SayCanPrompt(const std::string& suite, const std::string& description) const {
  return FillTemplate(saycan_template_,
                      {{"skills", fmt::format("{}", fmt::join(SkillLibrary(suite), ", "))}, {"description", description}});
}

const PaperTask* PromptLibrary::FindTask(const std::string& name) const {
  for (const auto& t : tasks_) {
    if (t.name == name || t.paper_name == name) return &t;
  }
  return nullptr;
}

const std::vector<std::string>& PromptLibrary::SkillLibrary(const std::string& suite) const {
  auto it = skills_.find(suite);
  if (it == skills_.end()) {
    std::vector<std::string> valid;
    for (const auto& [name, skills] : skills_) valid.push_back(name);
    throw std::logic_error(fmt::format("no SayCan skill library for suite '{}' in {}; valid: {}", suite,
                                       (dir_ / "saycan_skills.yaml").string(), fmt::join(valid, ", ")));
  }
  return it->second;
}

std::string FillTemplate(const std::string& text, const std::map<std::string, std::string>& values) {
  std::string out = text;
  for (const auto& [name, value] : values) {
    const std::string placeholder = "{" + name + "}";
    const size_t at = out.find(placeholder);
    if (at == std::string::npos) {
      throw std::logic_error(fmt::format("prompt template has no placeholder {}: {}", placeholder, text));
    }
    out.replace(at, placeholder.size(), value);
  }
  return out;
}

}  // namespace llm
