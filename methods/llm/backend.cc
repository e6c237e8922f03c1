#include "methods/llm/backend.h"

namespace llm {

std::string AsString(CompletionStatus status) {
  switch (status) {
    case CompletionStatus::kOk: return "ok";
    case CompletionStatus::kNotRecorded: return "not_recorded";
    case CompletionStatus::kConnectionFailed: return "connection_failed";
    case CompletionStatus::kTimeout: return "timeout";
    case CompletionStatus::kRateLimited: return "rate_limited";
    case CompletionStatus::kServerError: return "server_error";
    case CompletionStatus::kClientError: return "client_error";
    case CompletionStatus::kMalformedResponse: return "malformed_response";
  }
  return "unknown";
}

}  // namespace llm
