// Parsing an LLM's plan answer into (region, condition) pairs (paper Sec. 3.3). Accepts what LLMs actually
// emit: tuples with straight or curly quotes, {"a", "b"} pairs, JSON arrays and objects, numbered or
// bulleted lines ("1. grasp the can", "- can: grasp"), code fences, and prose around the list.
// Parsing does not judge: unknown conditions and unknown regions are the hallucination filter's job.
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace methods::plan {

// One step as the answer wrote it, quotes and surrounding punctuation removed.
struct ParsedStep {
  std::string region;     // e.g. "bin 1"
  std::string condition;  // e.g. "place", lower case, as written otherwise
  std::string source;     // the fragment of the answer it came from
  bool swapped = false;   // written as (condition, region) and swapped into place
};

enum class ParseStatus {
  kOk,           // at least one step
  kEmptyAnswer,  // the answer is empty or only white space
  kNoSteps,      // text, but nothing that reads as a (region, condition) pair
};
std::string AsString(ParseStatus status);

// Which shape the steps were found in.
enum class PlanFormat { kNone, kBracketed, kLines };
std::string AsString(PlanFormat format);

struct ParsedPlan {
  ParseStatus status = ParseStatus::kNoSteps;
  PlanFormat format = PlanFormat::kNone;
  std::vector<ParsedStep> steps;     // in the answer's order
  std::vector<std::string> ignored;  // bracketed groups or list lines that did not read as a pair
};

// Parses an answer. Never throws.
ParsedPlan ParsePlan(const std::string& answer);

// The items of an answer that is "a list of robot skills" (SayCan, App. E.4): the elements of the first
// [...] list, else the bulleted/numbered lines, else the comma-separated parts of a single line.
std::vector<std::string> ParseItemList(const std::string& answer);

// The answer with curly quotes, guillemets, full-width brackets, dashes, arrows and non-breaking spaces
// replaced by ASCII, backticks and code-fence lines removed.
std::string NormalizeAnswerText(const std::string& answer);

// The stage termination condition a word names (grasp, place, push, open, close, turn), accepting case and
// inflections ("Grasped", "placing", "turns"); nullopt for anything else.
std::optional<std::string> CanonicalCondition(const std::string& word);

}  // namespace methods::plan
