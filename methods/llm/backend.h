// The LLM boundary: one pure-virtual call, Backend::Complete. Backends: RecordedBackend
// (offline answers from prompts/recorded, the default), OpenAiBackend (any OpenAI-compatible
// /v1/chat/completions endpoint), RecordingBackend (a live backend whose answers are written to the store).
#pragma once

#include <functional>
#include <string>

namespace llm {

// Expected outcomes of one completion; anything but kOk comes with Completion::error.
enum class CompletionStatus {
  kOk,                 // text holds the model's answer
  kNotRecorded,        // recorded backend: no stored answer for this (model, temperature, prompt)
  kConnectionFailed,   // could not connect (after every retry)
  kTimeout,            // the endpoint did not answer within the timeout (after every retry)
  kRateLimited,        // HTTP 429 on every attempt
  kServerError,        // HTTP 5xx on every attempt
  kClientError,        // HTTP 4xx other than 429 (bad key, unknown model, bad request): not retried
  kMalformedResponse,  // HTTP 200 whose body is not a chat completion with a message
};
std::string AsString(CompletionStatus status);

// One chat completion request: a system and a user message.
struct CompletionRequest {
  std::string model = "gpt-4";  // model name as the endpoint knows it
  double temperature = 0;       // sampling temperature (the paper uses 0)
  std::string system;           // system message; empty: none is sent
  std::string prompt;           // the user message
  int max_tokens = 0;           // answer length limit in tokens; 0: the endpoint's default (not part of the key)
};

// The answer to one request.
struct Completion {
  CompletionStatus status = CompletionStatus::kOk;
  std::string text;      // the answer (kOk only)
  std::string error;     // what went wrong, naming the endpoint or key, and what to do (not kOk)
  int attempts = 0;      // HTTP attempts made (0 for the recorded backend)
  int http_status = 0;   // last HTTP status seen, 0 if none
  std::string origin;    // the file the answer was read from or recorded into (recorded backends), else ""
  explicit operator bool() const { return status == CompletionStatus::kOk; }
};

// An LLM. Thread-safety is stated by each implementation.
class Backend {
 public:
  virtual ~Backend() = default;
  // Answers one request; expected failures are returned as statuses, never thrown.
  virtual Completion Complete(const CompletionRequest& request) = 0;
};

// A Backend from a callable, for tests and adapters (OMPL's "a callable wherever a class is").
class FunctionBackend final : public Backend {
 public:
  using Fn = std::function<Completion(const CompletionRequest&)>;
  explicit FunctionBackend(Fn fn) : fn_(std::move(fn)) {}
  Completion Complete(const CompletionRequest& request) override { return fn_(request); }

 private:
  Fn fn_;
};

}  // namespace llm
