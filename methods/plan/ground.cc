#include "methods/plan/ground.h"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <functional>
#include <set>

namespace methods::plan {
namespace {

bool IsStopWord(const std::string& w) {
  static const std::set<std::string> kStop = {"of", "with", "in", "on", "into", "onto", "to", "from", "for",
                                              "and", "at", "its", "it", "your", "by"};
  return kStop.count(w) > 0;
}

bool IsNumber(const std::string& w) {
  return !w.empty() && std::all_of(w.begin(), w.end(), [](char c) { return std::isdigit(static_cast<unsigned char>(c)); });
}

std::string Singular(const std::string& w) {
  auto ends = [&](const char* s) {
    const std::string suffix(s);
    return w.size() > suffix.size() && w.compare(w.size() - suffix.size(), suffix.size(), suffix) == 0;
  };
  if (w.size() <= 3 || IsNumber(w)) return w;
  if (ends("ies")) return w.substr(0, w.size() - 3) + "y";
  if (ends("sses") || ends("xes") || ends("ches") || ends("shes")) return w.substr(0, w.size() - 2);
  if (ends("ss") || ends("us") || ends("is")) return w;
  if (ends("s")) return w.substr(0, w.size() - 1);
  return w;
}

// Content words mapped to their synonym group's canonical word, as a set.
std::set<std::string> CanonicalWords(const std::string& label, const SynonymTable& synonyms) {
  std::set<std::string> words;
  for (const auto& t : NormalizedTokens(label)) {
    if (IsStopWord(t)) continue;
    auto it = synonyms.find(t);
    words.insert(it == synonyms.end() ? t : it->second);
  }
  return words;
}

// The words before the first preposition ("cube in red bin" -> "cube"); "" when there is none or it comes first.
std::string HeadPhrase(const std::vector<std::string>& tokens) {
  static const std::set<std::string> kPrepositions = {"in", "on", "from", "inside", "with", "at", "near",
                                                      "into", "onto", "under", "beside", "behind"};
  for (size_t i = 1; i < tokens.size(); ++i) {
    if (kPrepositions.count(tokens[i]) == 0) continue;
    std::string head;
    for (size_t j = 0; j < i; ++j) head += (j ? " " : "") + tokens[j];
    return head;
  }
  return "";
}

std::set<std::string> Numbers(const std::set<std::string>& words) {
  std::set<std::string> out;
  for (const auto& w : words) {
    if (IsNumber(w)) out.insert(w);
  }
  return out;
}

// |A and B| / |A or B|; 0 when both carry numbers and the numbers differ ("bin 5" is not "bin 1").
double Overlap(const std::set<std::string>& a, const std::set<std::string>& b) {
  const auto na = Numbers(a), nb = Numbers(b);
  if (!na.empty() && !nb.empty() && na != nb) return 0;
  std::vector<std::string> both, either;
  std::set_intersection(a.begin(), a.end(), b.begin(), b.end(), std::back_inserter(both));
  std::set_union(a.begin(), a.end(), b.begin(), b.end(), std::back_inserter(either));
  return either.empty() ? 0 : static_cast<double>(both.size()) / static_cast<double>(either.size());
}

// Distinct targets; an object alone is dropped when a region of that same object also matched.
std::vector<GroundTarget> Distinct(const std::vector<GroundTarget>& targets) {
  std::vector<GroundTarget> unique;
  for (const auto& t : targets) {
    if (std::find(unique.begin(), unique.end(), t) == unique.end()) unique.push_back(t);
  }
  std::vector<GroundTarget> out;
  for (const auto& t : unique) {
    const bool covered = t.region_index < 0 && std::any_of(unique.begin(), unique.end(), [&](const GroundTarget& o) {
      return o.region_index >= 0 && o.object_index == t.object_index;
    });
    if (!covered) out.push_back(t);
  }
  return out;
}

}  // namespace

std::string AsString(GroundStatus status) {
  switch (status) {
    case GroundStatus::kGrounded: return "grounded";
    case GroundStatus::kAmbiguous: return "ambiguous";
    case GroundStatus::kNoMatch: return "no_match";
    case GroundStatus::kEmptyLabel: return "empty_label";
  }
  return "unknown";
}

std::string AsString(MatchKind kind) {
  switch (kind) {
    case MatchKind::kNone: return "none";
    case MatchKind::kExact: return "exact";
    case MatchKind::kNormalized: return "normalized";
    case MatchKind::kSynonym: return "synonym";
    case MatchKind::kTokenOverlap: return "token_overlap";
  }
  return "unknown";
}

std::vector<std::string> NormalizedTokens(const std::string& label) {
  // Lower case; anything but letters and digits separates words, and so does a letter-digit boundary.
  std::string spaced;
  for (size_t i = 0; i < label.size(); ++i) {
    const unsigned char c = static_cast<unsigned char>(label[i]);
    const bool alnum = std::isalnum(c) != 0;
    if (i > 0 && alnum && !spaced.empty() && spaced.back() != ' ' &&
        (std::isdigit(c) != 0) != (std::isdigit(static_cast<unsigned char>(spaced.back())) != 0)) {
      spaced += ' ';
    }
    spaced += alnum ? static_cast<char>(std::tolower(c)) : ' ';
  }
  std::vector<std::string> tokens;
  size_t start = 0;
  while (start < spaced.size()) {
    const size_t end = std::min(spaced.find(' ', start), spaced.size());
    const std::string word = spaced.substr(start, end - start);
    if (!word.empty() && word != "the" && word != "a" && word != "an") tokens.push_back(Singular(word));
    start = end + 1;
  }
  return tokens;
}

std::string SceneTargets(const envs::TaskInfo& task) {
  auto one = [](const std::string& name, const std::vector<std::string>& labels) {
    std::string quoted;
    for (const std::string& l : labels) quoted += fmt::format("{}'{}'", quoted.empty() ? "" : ", ", l);
    return quoted.empty() ? name : fmt::format("{} ({})", name, quoted);
  };
  std::string objects, regions;
  for (const envs::ObjectInfo& o : task.objects) objects += (objects.empty() ? "" : ", ") + one(o.name, o.labels);
  for (const envs::RegionInfo& r : task.regions) regions += (regions.empty() ? "" : ", ") + one(r.name, r.labels);
  return fmt::format("objects {}; regions {}", objects.empty() ? "(none)" : objects,
                     regions.empty() ? "(none)" : regions);
}

Grounder::Grounder(const envs::TaskInfo& task, const SynonymTable& synonyms) : synonyms_(synonyms) {
  for (int o = 0; o < static_cast<int>(task.objects.size()); ++o) {
    const auto& obj = task.objects[o];
    const GroundTarget target{o, -1, obj.name};
    entries_.push_back({obj.name, target});
    for (const auto& label : obj.labels) entries_.push_back({label, target});
  }
  for (int r = 0; r < static_cast<int>(task.regions.size()); ++r) {
    const auto& region = task.regions[r];
    const GroundTarget target{region.object_index, r, region.name};
    entries_.push_back({region.name, target});
    for (const auto& label : region.labels) entries_.push_back({label, target});
  }
}

// The first stage whose best score is positive decides: one distinct target is kGrounded, several kAmbiguous.
Grounding Grounder::Decide(const std::vector<std::pair<MatchKind, Score>>& stages) const {
  Grounding out;
  for (const auto& [kind, score] : stages) {
    double best = 0;
    for (const auto& e : entries_) best = std::max(best, score(e));
    if (best <= 0) continue;
    std::vector<GroundTarget> hits;
    std::vector<const Entry*> hit_entries;
    for (const auto& e : entries_) {
      if (score(e) == best) {
        hits.push_back(e.target);
        hit_entries.push_back(&e);
      }
    }
    const std::vector<GroundTarget> targets = Distinct(hits);
    out.match = kind;
    out.score = best;
    if (targets.size() == 1) {
      out.status = GroundStatus::kGrounded;
      out.target = targets.front();
      for (const Entry* e : hit_entries) {
        if (e->target == out.target && out.matched_label.empty()) out.matched_label = e->label;
      }
    } else {
      out.status = GroundStatus::kAmbiguous;
      out.candidates = targets;
    }
    return out;
  }
  return out;
}

Grounding Grounder::Ground(const std::string& label) const {
  const std::vector<std::string> tokens = NormalizedTokens(label);
  if (tokens.empty()) {
    Grounding empty;
    empty.status = GroundStatus::kEmptyLabel;
    return empty;
  }
  const std::set<std::string> words = CanonicalWords(label, synonyms_);

  // The whole label: exact, normalized, synonyms.
  Grounding whole = Decide({
      {MatchKind::kExact, [&](const Entry& e) { return e.label == label ? 1.0 : 0.0; }},
      {MatchKind::kNormalized, [&](const Entry& e) { return NormalizedTokens(e.label) == tokens ? 1.0 : 0.0; }},
      {MatchKind::kSynonym,
       [&](const Entry& e) { return !words.empty() && CanonicalWords(e.label, synonyms_) == words ? 1.0 : 0.0; }},
  });
  if (whole.status != GroundStatus::kNoMatch) return whole;
  // The head of a phrase with a preposition names the thing: "cube in red bin" is the cube.
  Grounding head;
  const std::string head_phrase = HeadPhrase(tokens);
  if (!head_phrase.empty()) head = Ground(head_phrase);
  if (head.status == GroundStatus::kGrounded) return head;
  // Token overlap of the whole label.
  Grounding overlap = Decide({{MatchKind::kTokenOverlap, [&](const Entry& e) {
                                 const double s = Overlap(words, CanonicalWords(e.label, synonyms_));
                                 return s >= kMinOverlap ? s : 0.0;
                               }}});
  return overlap.status != GroundStatus::kNoMatch ? overlap : head;
}

}  // namespace methods::plan
