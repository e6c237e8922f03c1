// Offline backends over a ResponseStore: RecordedBackend answers from it (the default everywhere), and
// RecordingBackend asks a live backend and writes every answer into it (`llm.record: true`).
#pragma once

#include "methods/llm/backend.h"
#include "methods/llm/response_store.h"

namespace llm {

// Answers only what the store holds; a miss is kNotRecorded with an error naming the key, the model and how
// to record. Thread-safe (reads only).
class RecordedBackend final : public Backend {
 public:
  // store must outlive this backend.
  explicit RecordedBackend(const ResponseStore* store) : store_(store) {}
  Completion Complete(const CompletionRequest& request) override;

 private:
  const ResponseStore* store_;
};

// Forwards to a live backend and stores each successful answer (replacing an older answer to the same
// request). Failures are returned unchanged and not stored. Not thread-safe.
class RecordingBackend final : public Backend {
 public:
  // live and store must outlive this backend; source_label names the endpoint in each entry's `source`.
  RecordingBackend(Backend* live, ResponseStore* store, std::string source_label)
      : live_(live), store_(store), source_label_(std::move(source_label)) {}
  Completion Complete(const CompletionRequest& request) override;

 private:
  Backend* live_;
  ResponseStore* store_;
  std::string source_label_;
};

}  // namespace llm
