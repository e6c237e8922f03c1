#include "methods/llm/recorded_backend.h"

#include <fmt/format.h>

#include <chrono>
#include <ctime>

namespace llm {
namespace {

std::string UtcNow() {
  const std::time_t now = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
  std::tm utc{};
  gmtime_r(&now, &utc);
  char buffer[32];
  std::strftime(buffer, sizeof(buffer), "%Y-%m-%dT%H:%M:%SZ", &utc);
  return buffer;
}

}  // namespace

Completion RecordedBackend::Complete(const CompletionRequest& request) {
  Completion out;
  if (const StoredResponse* stored = store_->Find(request)) {
    out.text = stored->response;
    out.origin = stored->path.string();
    return out;
  }
  out.status = CompletionStatus::kNotRecorded;
  out.error = fmt::format(
      "no recorded LLM answer for model '{}' at temperature {} (key {}) in {} ({} answers stored). "
      "Record one against a live OpenAI-compatible endpoint with the parameters llm.backend=openai "
      "llm.record=true (plus llm.base_url, and the API key in the variable llm.api_key_env names), e.g. "
      "`psl-llm ask --task <task> --backend openai --record`, or pick a model/temperature/prompt that is "
      "recorded (`psl-llm list`); see methods/llm/README.md, 'Recording new answers'",
      request.model, request.temperature, ResponseStore::Key(request), store_->dir().string(), store_->size());
  return out;
}

Completion RecordingBackend::Complete(const CompletionRequest& request) {
  Completion out = live_->Complete(request);
  if (out) {
    const std::string source = fmt::format("recorded {} from {}", UtcNow(), source_label_);
    out.origin = store_->Put(request, out.text, source).path.string();
  }
  return out;
}

}  // namespace llm
