// Grounding a plan step's region label ("bin 1", "silver peg") to the scene's objects and regions through
// their language labels (envs::TaskInfo). Stages, first match wins: exact label, normalized label (case,
// punctuation, articles, plurals, "bin1" = "bin 1"), synonyms (prompts/synonyms.yaml), the head of a phrase
// with a preposition ("cube in red bin" -> "cube"), then token overlap. Several distinct matches at the
// deciding stage are reported as kAmbiguous with the candidates, never resolved by a guess.
#pragma once

#include <functional>
#include <map>
#include <string>
#include <vector>

#include "envs/env.h"

namespace methods::plan {

enum class GroundStatus {
  kGrounded,    // exactly one target
  kAmbiguous,   // several targets match equally well (candidates lists them)
  kNoMatch,     // nothing in the scene matches
  kEmptyLabel,  // the label is empty after normalization
};
std::string AsString(GroundStatus status);

// How the label matched.
enum class MatchKind { kNone, kExact, kNormalized, kSynonym, kTokenOverlap };
std::string AsString(MatchKind kind);

// What a label names: an object, a region, or a region together with the object it belongs to
// (a peg, a door handle).
struct GroundTarget {
  int object_index = -1;  // index into TaskInfo::objects, -1 if none
  int region_index = -1;  // index into TaskInfo::regions, -1 if none
  std::string name;       // the region's name if any, else the object's
  bool operator==(const GroundTarget& o) const { return object_index == o.object_index && region_index == o.region_index; }
};

struct Grounding {
  GroundStatus status = GroundStatus::kNoMatch;
  MatchKind match = MatchKind::kNone;
  GroundTarget target;                  // kGrounded only
  std::vector<GroundTarget> candidates;  // kAmbiguous: every equally good target
  std::string matched_label;            // the scene label that matched (kGrounded)
  double score = 0;                     // token-overlap score in [0, 1] (1 for the other match kinds)
  explicit operator bool() const { return status == GroundStatus::kGrounded; }
};

// Word -> canonical word (PromptLibrary::synonyms()).
using SynonymTable = std::map<std::string, std::string>;

// The normalized tokens of a label: lower case, punctuation and '_' as spaces, "bin1" -> "bin 1",
// articles removed, plural nouns made singular.
std::vector<std::string> NormalizedTokens(const std::string& label);

// What a task's scene offers to a plan, for error messages: "objects cube ('cube in red bin', 'cube'), red_bin
// ('red bin'); regions blue_bin ('blue bin')" (each target's name and its language labels, in TaskInfo order).
std::string SceneTargets(const envs::TaskInfo& task);

// Grounds labels against one task's scene. Holds references: task and synonyms must outlive it.
class Grounder {
 public:
  Grounder(const envs::TaskInfo& task, const SynonymTable& synonyms);

  // Grounds one label.
  Grounding Ground(const std::string& label) const;

  // Minimum token-overlap score (|A and B| / |A or B| over content words) for a kTokenOverlap match.
  static constexpr double kMinOverlap = 0.5;

 private:
  // One language label of one target.
  struct Entry {
    std::string label;
    GroundTarget target;
  };
  using Score = std::function<double(const Entry&)>;
  Grounding Decide(const std::vector<std::pair<MatchKind, Score>>& stages) const;

  std::vector<Entry> entries_;
  const SynonymTable& synonyms_;
};

}  // namespace methods::plan
