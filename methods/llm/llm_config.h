// The declared `llm.*` parameters, the config they resolve to, and the backend that config builds.
// Methods that call an LLM (psl, saycan) append LlmParams() to their MethodInfo::params.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "harness/api/param_table.h"
#include "harness/api/params.h"
#include "methods/llm/backend.h"

namespace llm {

// Where answers come from: the recorded store (offline), or an OpenAI-compatible endpoint.
enum class BackendKind { kRecorded, kOpenAi };
inline constexpr harness::EnumName<BackendKind> kBackendNames[] = {{BackendKind::kRecorded, "recorded"},
                                                                   {BackendKind::kOpenAi, "openai"}};

struct LlmConfig {
  BackendKind backend = BackendKind::kRecorded;
  std::string model = "gpt-4";                         // model name (part of the recorded key)
  double temperature = 0;                              // sampling temperature (part of the recorded key)
  std::string base_url = "https://api.openai.com/v1";  // OpenAI-compatible endpoint root (openai only)
  std::string api_key_env = "OPENAI_API_KEY";          // variable holding the API key; "" sends none (openai only)
  double timeout_s = 60;                               // per-attempt timeout, s (openai only)
  int retries = 4;                                     // retries on 429/5xx/timeouts (openai only)
  double backoff_s = 1.0;                              // first retry wait, s, doubling (openai only)
  std::string ca_cert;                                 // PEM CA file for https; "" = system store (openai only)
  bool record = false;                                 // write live answers into the store (openai only)
  std::string store;                                   // recorded answers folder; "" = <source>/prompts/recorded

  bool operator==(const LlmConfig&) const = default;
};

// The one declaration of every llm.* key: specs and reading both come from it.
const harness::ParamTable<LlmConfig>& LlmParamTable();
// Declarations of every llm.* key with its default.
std::vector<harness::ParamSpec> LlmParams();
// Reads the llm.* keys of a cell's resolved parameters.
LlmConfig LlmConfigFromParams(const harness::ParamSet& params);

// The backend a config names, owning its store and live backend:
//   recorded            -> RecordedBackend over the store
//   openai              -> OpenAiBackend
//   openai + record     -> RecordingBackend(OpenAiBackend, store)
// Throws std::logic_error for llm.record with llm.backend=recorded, a bad base_url or a missing API key variable.
std::unique_ptr<Backend> MakeBackend(const LlmConfig& config);

}  // namespace llm
