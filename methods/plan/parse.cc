#include "methods/plan/parse.h"

#include <algorithm>
#include <cctype>
#include <regex>
#include <sstream>
#include <utility>

namespace methods::plan {
namespace {

// ---------------------------------------------------------------------------------------------------------
// Text helpers

std::string Trim(const std::string& s, const char* chars = " \t\r\n") {
  const size_t b = s.find_first_not_of(chars);
  if (b == std::string::npos) return "";
  return s.substr(b, s.find_last_not_of(chars) - b + 1);
}

std::string Lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

// A field's value: white space collapsed, quotes, angle brackets and trailing punctuation stripped.
std::string CleanField(const std::string& s) {
  std::string collapsed;
  for (char c : s) {
    const bool space = std::isspace(static_cast<unsigned char>(c));
    if (space && (collapsed.empty() || collapsed.back() == ' ')) continue;
    collapsed += space ? ' ' : c;
  }
  return Trim(collapsed, " \"'<>.;!?*");
}

bool IsAlnum(char c) { return std::isalnum(static_cast<unsigned char>(c)) != 0; }

// ---------------------------------------------------------------------------------------------------------
// Bracket tree: every (), [] and {} group outside quotes, with its comma-separated elements.

struct Element {
  std::string key;       // text before a ':' in this element (JSON objects), if any
  std::string value;     // text (and quoted strings) of the element
  bool has_key = false;
  bool has_group = false;  // a nested group sits in this element
};

struct Group {
  char open = 0;
  size_t begin = 0, end = 0;  // [begin, end) in the normalized text
  int parent = -1;            // index of the enclosing group, -1 at top level
  std::vector<Element> elements;
  std::vector<int> children;
};

// Brackets nested deeper than this are read as text (bounds the recursion on adversarial input).
constexpr size_t kMaxDepth = 32;

char Closer(char open) { return open == '(' ? ')' : open == '[' ? ']' : '}'; }

class TreeBuilder {
 public:
  explicit TreeBuilder(const std::string& text) : text_(text) {}

  std::vector<Group> Build() {
    std::vector<char> stack;
    size_t pos = 0;
    while (pos < text_.size()) {
      const char c = text_[pos];
      if (c == '(' || c == '[' || c == '{') {
        ParseGroup(&pos, -1, &stack);
      } else {
        ++pos;
      }
    }
    return std::move(groups_);
  }

 private:
  // Reads a quoted string at pos (a '"', or a '\'' not preceded by a letter); returns false if none starts there.
  bool ReadQuoted(size_t* pos, std::string* out) {
    const char q = text_[*pos];
    if (q != '"' && q != '\'') return false;
    if (q == '\'' && *pos > 0 && IsAlnum(text_[*pos - 1])) return false;  // an apostrophe: "Here's"
    for (size_t i = *pos + 1; i < text_.size(); ++i) {
      if (text_[i] == '\n') break;  // an unterminated quote ends with its line
      if (text_[i] == q && (q == '"' || i + 1 >= text_.size() || !IsAlnum(text_[i + 1]))) {
        *out = text_.substr(*pos + 1, i - *pos - 1);
        *pos = i + 1;
        return true;
      }
    }
    *out = text_.substr(*pos + 1, text_.find('\n', *pos) - *pos - 1);
    *pos = std::min(text_.find('\n', *pos), text_.size());
    return true;
  }

  // Parses the group opening at *pos; leaves *pos after its closer (or where an ancestor's closer begins).
  int ParseGroup(size_t* pos, int parent, std::vector<char>* stack) {
    const int index = static_cast<int>(groups_.size());
    groups_.push_back(Group{text_[*pos], *pos, 0, parent, {}, {}});
    if (parent >= 0) groups_[parent].children.push_back(index);
    stack->push_back(text_[*pos]);
    ++*pos;
    Element current;
    auto flush = [&] {
      current.value = CleanField(current.value);
      current.key = CleanField(current.key);
      groups_[index].elements.push_back(current);
      current = Element{};
    };
    while (*pos < text_.size()) {
      const char c = text_[*pos];
      std::string quoted;
      if (ReadQuoted(pos, &quoted)) {
        current.value += " " + quoted + " ";
      } else if ((c == '(' || c == '[' || c == '{') && stack->size() < kMaxDepth) {
        current.has_group = true;
        ParseGroup(pos, index, stack);
      } else if (c == ')' || c == ']' || c == '}') {
        const bool mine = c == Closer(groups_[index].open);
        const bool ancestors = std::any_of(stack->begin(), stack->end() - 1, [c](char o) { return Closer(o) == c; });
        if (mine || ancestors) {
          if (mine) ++*pos;  // an ancestor's closer also ends this (unclosed) group
          break;
        }
        ++*pos;  // a stray closer: ignored
      } else if (c == ',') {
        flush();
        ++*pos;
      } else if (c == ':' && !current.has_key) {
        current.key = current.value;
        current.value.clear();
        current.has_key = true;
        ++*pos;
      } else {
        current.value += c;
        ++*pos;
      }
    }
    flush();
    groups_[index].end = *pos;
    stack->pop_back();
    return index;
  }

  const std::string& text_;
  std::vector<Group> groups_;
};

// ---------------------------------------------------------------------------------------------------------
// Steps from groups

bool IsRegionKey(const std::string& key) {
  static const char* kKeys[] = {"region", "object", "object/region", "target", "target region", "location",
                                "obj", "item", "name", "object region", "object or region"};
  const std::string k = Lower(key);
  return std::any_of(std::begin(kKeys), std::end(kKeys), [&](const char* s) { return k == s; });
}

bool IsConditionKey(const std::string& key) {
  static const char* kKeys[] = {"condition", "operator", "termination", "termination condition",
                                "stage termination condition", "stage_termination_condition", "termination_condition",
                                "action", "op", "stage condition"};
  const std::string k = Lower(key);
  return std::any_of(std::begin(kKeys), std::end(kKeys), [&](const char* s) { return k == s; });
}

ParsedStep MakeStep(std::string region, std::string condition, std::string source) {
  ParsedStep step{std::move(region), Lower(std::move(condition)), std::move(source), false};
  if (CanonicalCondition(step.region) && !CanonicalCondition(step.condition)) {
    std::swap(step.region, step.condition);
    step.condition = Lower(step.condition);
    step.swapped = true;
  }
  return step;
}

// The steps a group without nested groups holds: one for a pair or a {region:, condition:} object, one per
// entry of a {"can": "grasp", ...} object, none otherwise.
std::vector<ParsedStep> StepsOfLeaf(const Group& g, const std::string& text) {
  const std::string source = text.substr(g.begin, g.end - g.begin);
  std::vector<Element> elements;
  for (const auto& e : g.elements) {
    if (!e.value.empty() || !e.key.empty()) elements.push_back(e);
  }
  const bool all_keyed = !elements.empty() && std::all_of(elements.begin(), elements.end(),
                                                          [](const Element& e) { return e.has_key; });
  if (all_keyed) {
    std::string region, condition;
    for (const auto& e : elements) {
      if (IsRegionKey(e.key)) region = e.value;
      if (IsConditionKey(e.key)) condition = e.value;
    }
    if (!region.empty() && !condition.empty()) return {MakeStep(region, condition, source)};
    std::vector<ParsedStep> steps;
    for (const auto& e : elements) {
      if (!IsRegionKey(e.key) && !IsConditionKey(e.key) && !e.key.empty() && !e.value.empty()) {
        steps.push_back(MakeStep(e.key, e.value, source));
      }
    }
    return steps;
  }
  const bool any_keyed = std::any_of(elements.begin(), elements.end(), [](const Element& e) { return e.has_key; });
  if (!any_keyed && elements.size() == 2) return {MakeStep(elements[0].value, elements[1].value, source)};
  return {};
}

// Collects the steps of every leaf below (and including) group i, in order.
void CollectSteps(const std::vector<Group>& groups, int i, const std::string& text, std::vector<ParsedStep>* steps,
                  std::vector<std::string>* ignored) {
  const Group& g = groups[i];
  if (g.children.empty()) {
    auto found = StepsOfLeaf(g, text);
    if (found.empty()) ignored->push_back(text.substr(g.begin, g.end - g.begin));
    steps->insert(steps->end(), found.begin(), found.end());
    return;
  }
  for (int child : g.children) CollectSteps(groups, child, text, steps, ignored);
}

// Steps from the bracket tree. When a top-level [...] list holds steps, only the first such list counts, so
// that parentheses in prose around it are not read as steps.
void StepsFromBrackets(const std::string& text, ParsedPlan* plan) {
  const std::vector<Group> groups = TreeBuilder(text).Build();
  std::vector<int> top;
  for (int i = 0; i < static_cast<int>(groups.size()); ++i) {
    if (groups[i].parent < 0) top.push_back(i);
  }
  for (int i : top) {
    if (groups[i].open != '[') continue;
    std::vector<ParsedStep> steps;
    std::vector<std::string> ignored;
    CollectSteps(groups, i, text, &steps, &ignored);
    if (!steps.empty()) {
      plan->steps = std::move(steps);
      plan->ignored = std::move(ignored);
      return;
    }
  }
  for (int i : top) CollectSteps(groups, i, text, &plan->steps, &plan->ignored);
}

// ---------------------------------------------------------------------------------------------------------
// Steps from list lines ("1. grasp the can", "- bin 1: place", "Step 2 - place, bin 1")

std::string WithoutArticle(std::string s) {
  for (const char* article : {"the ", "a ", "an "}) {
    if (Lower(s).rfind(article, 0) == 0) return s.substr(std::string(article).size());
  }
  return s;
}

std::optional<ParsedStep> StepOfLine(const std::string& line) {
  for (const char* sep : {"->", " - ", ": ", ",", "\t", " = "}) {
    const size_t at = line.find(sep);
    if (at == std::string::npos) continue;
    const std::string a = CleanField(line.substr(0, at));
    const std::string b = CleanField(line.substr(at + std::string(sep).size()));
    if (a.empty() || b.empty()) return std::nullopt;
    if (CanonicalCondition(a) || CanonicalCondition(b)) return MakeStep(a, b, line);
    break;  // no condition in either field: try the verb-first reading of the line below
  }
  // Verb first: "grasp the can", "Place in bin 1" (the region is what follows, up to a separator).
  std::istringstream words(line);
  std::string verb;
  words >> verb;
  if (!CanonicalCondition(CleanField(verb))) return std::nullopt;
  std::string rest;
  std::getline(words, rest);
  rest = rest.substr(0, rest.find_first_of(",;"));
  for (const char* prep : {"in ", "into ", "on ", "onto "}) {
    if (Lower(Trim(rest)).rfind(prep, 0) == 0) rest = Trim(rest).substr(std::string(prep).size());
  }
  rest = CleanField(WithoutArticle(CleanField(rest)));
  if (rest.empty()) return std::nullopt;
  return ParsedStep{rest, Lower(CleanField(verb)), line, false};
}

// A list-item prefix: "-", "*", "+", "1.", "2)", "(3)", "Step 4:".
const std::regex& BulletRegex() {
  static const std::regex bullet(R"(^\s*(?:[-*+]|\d+\s*[.):]|\(\d+\)|step\s*\d+\s*[:.)-]?)\s*)", std::regex::icase);
  return bullet;
}

void StepsFromLines(const std::string& text, ParsedPlan* plan) {
  const std::regex& kBullet = BulletRegex();
  std::vector<std::pair<bool, std::string>> lines;  // (bulleted, content)
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) {
    std::smatch m;
    const bool bulleted = std::regex_search(line, m, kBullet) && m.length(0) > 0 && m.position(0) == 0;
    const std::string content = Trim(bulleted ? m.suffix().str() : line);
    if (!content.empty()) lines.emplace_back(bulleted, content);
  }
  const bool any_bulleted = std::any_of(lines.begin(), lines.end(), [](const auto& l) { return l.first; });
  for (const auto& [bulleted, content] : lines) {
    if (any_bulleted && !bulleted) continue;
    if (auto step = StepOfLine(content)) {
      plan->steps.push_back(*step);
    } else {
      plan->ignored.push_back(content);
    }
  }
}

// Replacements that make LLM typography plain ASCII.
const std::vector<std::pair<std::string, std::string>>& Replacements() {
  static const std::vector<std::pair<std::string, std::string>> table = {
      {"\u201c", "\""}, {"\u201d", "\""}, {"\u201e", "\""}, {"\u201f", "\""}, {"\u2033", "\""},
      {"\u00ab", "\""}, {"\u00bb", "\""}, {"\u2018", "'"},  {"\u2019", "'"},  {"\u201a", "'"},
      {"\u201b", "'"},  {"\u2032", "'"},  {"\uff08", "("},  {"\uff09", ")"},  {"\uff3b", "["},
      {"\uff3d", "]"},  {"\uff5b", "{"},  {"\uff5d", "}"},  {"\uff0c", ","},  {"\u2013", "-"},
      {"\u2014", "-"},  {"\u2192", "->"}, {"\u00a0", " "},  {"\u2022", "-"},  {"`", ""},
  };
  return table;
}

}  // namespace

std::string AsString(ParseStatus status) {
  switch (status) {
    case ParseStatus::kOk: return "ok";
    case ParseStatus::kEmptyAnswer: return "empty_answer";
    case ParseStatus::kNoSteps: return "no_steps";
  }
  return "unknown";
}

std::string AsString(PlanFormat format) {
  switch (format) {
    case PlanFormat::kNone: return "none";
    case PlanFormat::kBracketed: return "bracketed";
    case PlanFormat::kLines: return "lines";
  }
  return "unknown";
}

std::string NormalizeAnswerText(const std::string& answer) {
  std::string text;
  std::istringstream in(answer);
  for (std::string line; std::getline(in, line);) {
    if (Trim(line).rfind("```", 0) == 0) continue;  // a code fence, with or without a language tag
    text += line + "\n";
  }
  for (const auto& [from, to] : Replacements()) {
    for (size_t at = text.find(from); at != std::string::npos; at = text.find(from, at + to.size())) {
      text.replace(at, from.size(), to);
    }
  }
  return text;
}

std::optional<std::string> CanonicalCondition(const std::string& word) {
  static const std::vector<std::pair<std::string, std::vector<std::string>>> kForms = {
      {"grasp", {"grasp", "grasps", "grasped", "grasping"}},
      {"place", {"place", "places", "placed", "placing"}},
      {"push", {"push", "pushes", "pushed", "pushing"}},
      {"open", {"open", "opens", "opened", "opening"}},
      {"close", {"close", "closes", "closed", "closing"}},
      {"turn", {"turn", "turns", "turned", "turning"}},
  };
  const std::string w = Lower(CleanField(word));
  for (const auto& [canonical, forms] : kForms) {
    if (std::find(forms.begin(), forms.end(), w) != forms.end()) return canonical;
  }
  return std::nullopt;
}

std::vector<std::string> ParseItemList(const std::string& answer) {
  const std::string text = NormalizeAnswerText(answer);
  std::vector<std::string> items;
  // The first top-level [...] list whose elements are plain items.
  for (const Group& g : TreeBuilder(text).Build()) {
    if (g.parent >= 0 || g.open != '[' || !g.children.empty()) continue;
    for (const auto& e : g.elements) {
      if (!e.value.empty() && !e.has_key) items.push_back(e.value);
    }
    if (!items.empty()) return items;
  }
  // Otherwise list lines (bulleted ones only, when there are any).
  const std::regex& kBullet = BulletRegex();
  std::vector<std::pair<bool, std::string>> found;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) {
    std::smatch m;
    const bool bulleted = std::regex_search(line, m, kBullet) && m.position(0) == 0;
    const std::string content = CleanField(bulleted ? m.suffix().str() : line);
    if (!content.empty()) found.emplace_back(bulleted, content);
  }
  const bool any_bulleted = std::any_of(found.begin(), found.end(), [](const auto& l) { return l.first; });
  for (const auto& [bulleted, content] : found) {
    if (!any_bulleted || bulleted) items.push_back(content);
  }
  // A single line: its comma-separated parts.
  if (items.size() == 1 && !any_bulleted) {
    std::vector<std::string> parts;
    std::istringstream one(items.front());
    for (std::string part; std::getline(one, part, ',');) {
      if (!CleanField(part).empty()) parts.push_back(CleanField(part));
    }
    return parts;
  }
  return items;
}

ParsedPlan ParsePlan(const std::string& answer) {
  ParsedPlan plan;
  const std::string text = NormalizeAnswerText(answer);
  if (Trim(text).empty()) {
    plan.status = ParseStatus::kEmptyAnswer;
    return plan;
  }
  StepsFromBrackets(text, &plan);
  plan.format = PlanFormat::kBracketed;
  if (plan.steps.empty()) {
    plan.ignored.clear();
    StepsFromLines(text, &plan);
    plan.format = PlanFormat::kLines;
  }
  if (plan.steps.empty()) plan.format = PlanFormat::kNone;
  plan.status = plan.steps.empty() ? ParseStatus::kNoSteps : ParseStatus::kOk;
  return plan;
}

}  // namespace methods::plan
