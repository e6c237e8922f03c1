// The prompt material of prompts/: the PSL template (paper Sec. 3.3 / App. G), the SayCan template and skill
// libraries (App. E.4), every App. G task with its description and reported plan, and the grounding synonyms.
#pragma once

#include <filesystem>
#include <map>
#include <string>
#include <utility>
#include <vector>

namespace llm {

// One task of App. G.
struct PaperTask {
  std::string name;         // harness task name, e.g. "RS-Can"
  std::string paper_name;   // the heading App. G prints, e.g. "RS-PickPlaceCan"
  std::string suite;        // robosuite | metaworld | kitchen | obstructed (keys of saycan_skills.yaml)
  std::string description;  // the task description, verbatim
  std::vector<std::pair<std::string, std::string>> plan;  // the reported plan: (object/region, condition) pairs
};

// The folder prompts/ of this source tree.
std::filesystem::path DefaultPromptsDir();

// Everything under prompts/, loaded once. Immutable after construction, so thread-safe.
class PromptLibrary {
 public:
  // Loads psl_prompt.txt, saycan_prompt.txt, saycan_skills.yaml, tasks.yaml and synonyms.yaml from dir.
  // Throws std::logic_error naming the file and what is wrong.
  explicit PromptLibrary(const std::filesystem::path& dir = DefaultPromptsDir());

  // The PSL prompt for a task description (the template's {description} filled in).
  std::string PslPrompt(const std::string& description) const;
  // The SayCan prompt: the suite's skill library and the task description. Throws for an unknown suite.
  std::string SayCanPrompt(const std::string& suite, const std::string& description) const;

  const std::vector<PaperTask>& tasks() const { return tasks_; }
  // A task by harness name or App. G name; nullptr when App. G does not list it.
  const PaperTask* FindTask(const std::string& name) const;
  // A suite's SayCan skill library, in the paper's order. Throws for an unknown suite, naming the valid ones.
  const std::vector<std::string>& SkillLibrary(const std::string& suite) const;
  // Word -> canonical word of its synonym group (synonyms.yaml); canonical words map to themselves.
  const std::map<std::string, std::string>& synonyms() const { return synonyms_; }
  const std::filesystem::path& dir() const { return dir_; }

 private:
  std::filesystem::path dir_;
  std::string psl_template_;
  std::string saycan_template_;
  std::vector<PaperTask> tasks_;
  std::map<std::string, std::vector<std::string>> skills_;
  std::map<std::string, std::string> synonyms_;
};

// Replaces every "{name}" in a template by its value. Throws std::logic_error when a placeholder is missing.
std::string FillTemplate(const std::string& text, const std::map<std::string, std::string>& values);

}  // namespace llm
