#include "methods/llm/llm_config.h"

#include <fmt/format.h>

#include <stdexcept>

#include "methods/llm/openai_backend.h"
#include "methods/llm/recorded_backend.h"
#include "methods/llm/response_store.h"

namespace llm {
namespace {

// Owns the parts a configured backend is made of and forwards to the front one.
class ConfiguredBackend final : public Backend {
 public:
  ConfiguredBackend(std::unique_ptr<ResponseStore> store, std::unique_ptr<Backend> live, std::unique_ptr<Backend> front)
      : store_(std::move(store)), live_(std::move(live)), front_(std::move(front)) {}
  Completion Complete(const CompletionRequest& request) override { return front_->Complete(request); }

 private:
  std::unique_ptr<ResponseStore> store_;
  std::unique_ptr<Backend> live_;
  std::unique_ptr<Backend> front_;
};

}  // namespace

std::vector<harness::ParamSpec> LlmParams() {
  const LlmConfig d;
  return {
      harness::ChoiceParam("llm.backend", d.backend, {"recorded", "openai"},
                           "LLM backend: recorded answers in prompts/recorded (offline) or an OpenAI-compatible endpoint"),
      harness::StringParam("llm.model", d.model, "LLM model name (part of the recorded-answer key)"),
      harness::FloatParam("llm.temperature", d.temperature, 0.0, 2.0, "LLM sampling temperature (paper: 0)"),
      harness::StringParam("llm.base_url", d.base_url, "OpenAI-compatible endpoint root; /chat/completions is appended"),
      harness::StringParam("llm.api_key_env", d.api_key_env, "environment variable with the API key (\"\": no key)"),
      harness::FloatParam("llm.timeout_s", d.timeout_s, 0.01, 3600.0, "per-attempt HTTP timeout, s"),
      harness::IntParam("llm.retries", d.retries, 0, 20, "HTTP retries on 429/5xx/timeout, exponential backoff"),
      harness::FloatParam("llm.backoff_s", d.backoff_s, 0.0, 60.0, "wait before the first retry, s (doubles each retry)"),
      harness::StringParam("llm.ca_cert", d.ca_cert, "PEM file of CAs to trust for https (\"\": the system store)"),
      harness::BoolParam("llm.record", d.record, "with llm.backend=openai: write each answer into the recorded store"),
      harness::StringParam("llm.store", d.store_dir, "recorded answers folder (\"\": prompts/recorded of the source tree)"),
  };
}

LlmConfig LlmConfigFromParams(const harness::ParamSet& params) {
  LlmConfig c;
  c.backend = params.GetString("llm.backend");
  c.model = params.GetString("llm.model");
  c.temperature = params.GetFloat("llm.temperature");
  c.base_url = params.GetString("llm.base_url");
  c.api_key_env = params.GetString("llm.api_key_env");
  c.timeout_s = params.GetFloat("llm.timeout_s");
  c.retries = static_cast<int>(params.GetInt("llm.retries"));
  c.backoff_s = params.GetFloat("llm.backoff_s");
  c.ca_cert = params.GetString("llm.ca_cert");
  c.record = params.GetBool("llm.record");
  c.store_dir = params.GetString("llm.store");
  return c;
}

std::unique_ptr<Backend> MakeBackend(const LlmConfig& config) {
  auto store = std::make_unique<ResponseStore>(config.store_dir.empty() ? DefaultStoreDir()
                                                                        : std::filesystem::path(config.store_dir));
  if (config.backend == "recorded") {
    if (config.record) {
      throw std::logic_error("llm.record=true needs a live backend to record from: set llm.backend=openai "
                             "(and llm.base_url, llm.model, the API key variable)");
    }
    auto front = std::make_unique<RecordedBackend>(store.get());
    return std::make_unique<ConfiguredBackend>(std::move(store), nullptr, std::move(front));
  }
  if (config.backend == "openai") {
    OpenAiConfig oc;
    oc.base_url = config.base_url;
    oc.api_key_env = config.api_key_env;
    oc.timeout_s = config.timeout_s;
    oc.retries = config.retries;
    oc.backoff_s = config.backoff_s;
    oc.ca_cert_path = config.ca_cert;
    auto live = std::make_unique<OpenAiBackend>(oc);
    if (!config.record) return live;
    auto front = std::make_unique<RecordingBackend>(live.get(), store.get(), live->endpoint());
    return std::make_unique<ConfiguredBackend>(std::move(store), std::move(live), std::move(front));
  }
  throw std::logic_error(fmt::format("llm.backend '{}' is unknown; valid: recorded, openai", config.backend));
}

}  // namespace llm
