#include "methods/llm/openai_backend.h"

#include <fmt/format.h>
#include <httplib.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <nlohmann/json.hpp>
#include <regex>
#include <stdexcept>
#include <thread>

namespace llm {
namespace {

// What one HTTP attempt came to, before the retry decision.
struct Attempt {
  bool transient = false;  // worth retrying (429, 5xx, timeout, connection)
  Completion completion;
  double retry_after_s = -1;  // from a Retry-After header, s; -1 if none
};

std::string Snippet(const std::string& body) {
  std::string s = body.substr(0, 300);
  std::replace(s.begin(), s.end(), '\n', ' ');
  return body.size() > 300 ? s + "..." : s;
}

// The `error.message` an OpenAI-style error body carries, or the body itself.
std::string ErrorMessage(const std::string& body) {
  const nlohmann::json j = nlohmann::json::parse(body, nullptr, false);
  if (j.is_object() && j.contains("error")) {
    const auto& e = j["error"];
    if (e.is_object() && e.contains("message") && e["message"].is_string()) return e["message"].get<std::string>();
    if (e.is_string()) return e.get<std::string>();
  }
  return Snippet(body);
}

// elapsed_s tells a read timeout from a connection the server closed without answering (both are Error::Read).
Attempt Classify(const httplib::Result& result, const std::string& endpoint, double elapsed_s, double timeout_s) {
  Attempt a;
  Completion& c = a.completion;
  if (!result) {
    const httplib::Error err = result.error();
    a.transient = true;
    const bool timed_out = err == httplib::Error::ConnectionTimeout ||
                           (err == httplib::Error::Read && elapsed_s >= 0.9 * timeout_s);
    c.status = timed_out ? CompletionStatus::kTimeout : CompletionStatus::kConnectionFailed;
    c.error = fmt::format("{}: {} ({})", endpoint,
                          timed_out ? fmt::format("no answer within the timeout of {} s", timeout_s) : "request failed",
                          httplib::to_string(err));
    return a;
  }
  c.http_status = result->status;
  if (result->status >= 200 && result->status < 300) {
    std::string why;
    if (!ParseChatResponse(result->body, &c.text, &why)) {
      c.status = CompletionStatus::kMalformedResponse;
      c.error = fmt::format("{}: HTTP 200 but {}; body: {}", endpoint, why, Snippet(result->body));
    }
    return a;
  }
  if (result->has_header("Retry-After")) a.retry_after_s = std::atof(result->get_header_value("Retry-After").c_str());
  // Retried like the official OpenAI clients do: request timeout, conflict, rate limit, server errors.
  a.transient = result->status == 408 || result->status == 409 || result->status == 429 || result->status >= 500;
  c.status = result->status == 429 ? CompletionStatus::kRateLimited
             : result->status >= 500 ? CompletionStatus::kServerError
                                     : CompletionStatus::kClientError;
  c.error = fmt::format("{}: HTTP {}: {}", endpoint, result->status, ErrorMessage(result->body));
  if (result->status == 401) c.error += " (check the API key variable llm.api_key_env names)";
  if (result->status == 404) c.error += " (check llm.base_url and llm.model)";
  return a;
}

}  // namespace

OpenAiBackend::OpenAiBackend(OpenAiConfig config) : config_(std::move(config)) {
  static const std::regex kUrl(R"(^(https?://[^/\s]+)(/[^\s]*)?$)");
  std::smatch m;
  if (!std::regex_match(config_.base_url, m, kUrl)) {
    throw std::logic_error(fmt::format("llm.base_url '{}' is not a URL of the form http(s)://host[:port][/path], "
                                       "e.g. https://api.openai.com/v1 or http://127.0.0.1:8000/v1",
                                       config_.base_url));
  }
  origin_ = m[1].str();
  std::string prefix = m[2].str();
  while (!prefix.empty() && prefix.back() == '/') prefix.pop_back();
  path_ = prefix + "/chat/completions";
  if (!config_.api_key_env.empty()) {
    const char* key = std::getenv(config_.api_key_env.c_str());
    if (key == nullptr || *key == '\0') {
      throw std::logic_error(fmt::format("llm.backend=openai needs an API key in the environment variable '{}' "
                                         "(llm.api_key_env), which is not set; export it, or set "
                                         "llm.api_key_env to \"\" for an endpoint without authentication",
                                         config_.api_key_env));
    }
    api_key_ = key;
  }
}

std::string ChatRequestBody(const CompletionRequest& request) {
  nlohmann::json messages = nlohmann::json::array();
  if (!request.system.empty()) messages.push_back({{"role", "system"}, {"content", request.system}});
  messages.push_back({{"role", "user"}, {"content", request.prompt}});
  nlohmann::json body = {{"model", request.model}, {"temperature", request.temperature}, {"messages", messages}};
  if (request.max_tokens > 0) body["max_tokens"] = request.max_tokens;
  return body.dump();
}

bool ParseChatResponse(const std::string& body, std::string* text, std::string* error) {
  const nlohmann::json j = nlohmann::json::parse(body, nullptr, false);
  if (j.is_discarded()) {
    *error = "the body is not JSON";
    return false;
  }
  if (!j.is_object() || !j.contains("choices") || !j["choices"].is_array() || j["choices"].empty()) {
    *error = "the body has no 'choices' array";
    return false;
  }
  const auto& choice = j["choices"][0];
  if (!choice.is_object() || !choice.contains("message") || !choice["message"].is_object() ||
      !choice["message"].contains("content") || !choice["message"]["content"].is_string()) {
    *error = "choices[0] has no message.content string";
    return false;
  }
  *text = choice["message"]["content"].get<std::string>();
  return true;
}

Completion OpenAiBackend::Complete(const CompletionRequest& request) {
  httplib::Client client(origin_);
  if (!config_.ca_cert_path.empty()) client.set_ca_cert_path(config_.ca_cert_path);
  const auto timeout = std::chrono::microseconds(static_cast<int64_t>(config_.timeout_s * 1e6));
  client.set_connection_timeout(timeout);
  client.set_read_timeout(timeout);
  client.set_write_timeout(timeout);
  httplib::Headers headers;
  if (!api_key_.empty()) headers.emplace("Authorization", "Bearer " + api_key_);
  const std::string body = ChatRequestBody(request);

  Attempt attempt;
  for (int i = 0; i <= config_.retries; ++i) {
    if (i > 0) {
      // Exponential backoff; a server's Retry-After wins when it gives one. Both are capped.
      double wait = attempt.retry_after_s >= 0 ? attempt.retry_after_s : config_.backoff_s * std::pow(2.0, i - 1);
      wait = std::min(wait, config_.max_backoff_s);
      std::this_thread::sleep_for(std::chrono::microseconds(static_cast<int64_t>(wait * 1e6)));
    }
    const auto start = std::chrono::steady_clock::now();
    const httplib::Result result = client.Post(path_, headers, body, "application/json");
    const double elapsed_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    attempt = Classify(result, endpoint(), elapsed_s, config_.timeout_s);
    attempt.completion.attempts = i + 1;
    if (!attempt.transient) return attempt.completion;
  }
  attempt.completion.error += fmt::format(" (gave up after {} attempts; llm.retries={})",
                                          attempt.completion.attempts, config_.retries);
  return attempt.completion;
}

}  // namespace llm
