// Recorded LLM answers: a folder of JSON files (prompts/recorded/<model>/<name>.json), each holding one
// {model, temperature, system, prompt, response, source}. The key of an entry is the sha256 of
// (model, temperature, system, prompt), recomputed from the file's contents when the folder is loaded, so
// file names are free (the paper's answers are named by task; record mode names files by key).
#pragma once

#include <filesystem>
#include <map>
#include <string>

#include "methods/llm/backend.h"

namespace llm {

// One stored answer.
struct StoredResponse {
  std::string key;       // sha256 hex of (model, temperature, system, prompt)
  std::string model;
  double temperature = 0;
  std::string response;  // the model's answer, verbatim
  std::string source;    // provenance, e.g. "Dalal et al. (ICLR 2024), App. G, RS-Lift" or "recorded <date> from <url>"
  std::filesystem::path path;  // file it was loaded from or written to
};

// The folder prompts/recorded of this source tree.
std::filesystem::path DefaultStoreDir();

// Loads every *.json below a folder. Not thread-safe for Put; Find is safe once loading is done.
class ResponseStore {
 public:
  // Loads dir (recursively); a missing folder is an empty store. Throws std::logic_error naming the file
  // for a malformed entry, and for two entries with the same key and different answers.
  explicit ResponseStore(std::filesystem::path dir);

  // sha256 hex of the canonical JSON array [model, temperature, system, prompt].
  static std::string Key(const CompletionRequest& request);

  // The entry for this request, or nullptr.
  const StoredResponse* Find(const CompletionRequest& request) const;

  // Writes <dir>/<model>/<key>.json (replacing an older answer to the same request) and indexes it.
  const StoredResponse& Put(const CompletionRequest& request, const std::string& response, const std::string& source);

  const std::filesystem::path& dir() const { return dir_; }
  size_t size() const { return by_key_.size(); }

 private:
  void LoadFile(const std::filesystem::path& path);

  std::filesystem::path dir_;
  std::map<std::string, StoredResponse> by_key_;
};

}  // namespace llm
