// An OpenAI-compatible chat backend: POST <base_url>/chat/completions over HTTP or HTTPS (cpp-httplib with
// OpenSSL), with a timeout, and retries with exponential backoff on 408, 409, 429, 5xx, timeouts and
// refused connections. Works with api.openai.com and with local servers that speak the same API (vLLM, llama.cpp,
// Ollama's /v1).
#pragma once

#include <string>

#include "methods/llm/backend.h"

namespace llm {

struct OpenAiConfig {
  std::string base_url = "https://api.openai.com/v1";  // scheme://host[:port][/prefix]; /chat/completions is appended
  std::string api_key_env = "OPENAI_API_KEY";           // environment variable holding the key; empty: send no key
  double timeout_s = 60;      // connect and read timeout per attempt, s
  int retries = 4;            // extra attempts after the first on 408/409/429/5xx, timeouts, connection errors
  double backoff_s = 1.0;     // wait before the first retry, s; doubles each retry (a Retry-After header wins)
  double max_backoff_s = 30;  // cap on any single wait, s
  std::string ca_cert_path;   // PEM file of CA certificates to trust for https; "" = the system's store
};

// Thread-safe: each Complete opens its own connection.
class OpenAiBackend final : public Backend {
 public:
  // Throws std::logic_error for a base_url that is not http(s)://host[:port][/path], and when api_key_env
  // names a variable that is not set.
  explicit OpenAiBackend(OpenAiConfig config);
  Completion Complete(const CompletionRequest& request) override;

  // The endpoint's URL, e.g. "https://api.openai.com/v1/chat/completions".
  std::string endpoint() const { return origin_ + path_; }

 private:
  OpenAiConfig config_;
  std::string origin_;   // scheme://host[:port]
  std::string path_;     // /prefix/chat/completions
  std::string api_key_;  // empty: no Authorization header
};

// The chat completion request body for a request (JSON text).
std::string ChatRequestBody(const CompletionRequest& request);

// The answer text of a chat completion response body; returns false with *error set when the body is not
// JSON or holds no choices[0].message.content string.
bool ParseChatResponse(const std::string& body, std::string* text, std::string* error);

}  // namespace llm
