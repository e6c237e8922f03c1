#include "methods/llm/llm_config.h"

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

const harness::ParamTable<LlmConfig>& LlmParamTable() {
  using C = LlmConfig;
  static const auto table =
      harness::ParamTable<C>("llm.")
          .Enum(PSL_FIELD(C, backend), kBackendNames,
                "LLM backend: recorded answers in prompts/recorded (offline) or an OpenAI-compatible endpoint")
          .String(PSL_FIELD(C, model), "LLM model name (part of the recorded-answer key)")
          .Float(PSL_FIELD(C, temperature), 0.0, 2.0, "LLM sampling temperature (paper: 0)")
          .String(PSL_FIELD(C, base_url), "OpenAI-compatible endpoint root; /chat/completions is appended")
          .String(PSL_FIELD(C, api_key_env), "environment variable with the API key (\"\": no key)")
          .Float(PSL_FIELD(C, timeout_s), 0.01, 3600.0, "per-attempt HTTP timeout, s")
          .Int(PSL_FIELD(C, retries), 0, 20, "HTTP retries on 429/5xx/timeout, exponential backoff")
          .Float(PSL_FIELD(C, backoff_s), 0.0, 60.0, "wait before the first retry, s (doubles each retry)")
          .String(PSL_FIELD(C, ca_cert), "PEM file of CAs to trust for https (\"\": the system store)")
          .Bool(PSL_FIELD(C, record), "with llm.backend=openai: write each answer into the recorded store")
          .String(PSL_FIELD(C, store), "recorded answers folder (\"\": prompts/recorded of the source tree)");
  return table;
}

std::vector<harness::ParamSpec> LlmParams() { return LlmParamTable().Specs(); }

LlmConfig LlmConfigFromParams(const harness::ParamSet& params) { return LlmParamTable().Read(params); }

std::unique_ptr<Backend> MakeBackend(const LlmConfig& config) {
  auto store = std::make_unique<ResponseStore>(config.store.empty() ? DefaultStoreDir()
                                                                    : std::filesystem::path(config.store));
  switch (config.backend) {
    case BackendKind::kRecorded: {
      if (config.record) {
        throw std::logic_error("llm.record=true needs a live backend to record from: set llm.backend=openai "
                               "(and llm.base_url, llm.model, the API key variable)");
      }
      auto front = std::make_unique<RecordedBackend>(store.get());
      return std::make_unique<ConfiguredBackend>(std::move(store), nullptr, std::move(front));
    }
    case BackendKind::kOpenAi: {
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
  }
  throw std::logic_error("MakeBackend: llm::BackendKind value without a case");
}

}  // namespace llm
