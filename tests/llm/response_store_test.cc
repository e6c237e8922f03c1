// The recorded-answer store and backends: keys, misses that say how to record, record mode, bad files.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <random>
#include <unistd.h>

#include "methods/llm/llm_config.h"
#include "methods/llm/recorded_backend.h"
#include "methods/llm/response_store.h"
#include "tests/harness/param_table_checks.h"

namespace {

namespace fs = std::filesystem;

// A fresh, empty folder under the system temp dir, removed at the end of the test.
class TempDir {
 public:
  TempDir() {
    // Unique per process and call: several engineers' test runs share this machine's temp folder.
    path_ = fs::temp_directory_path() /
            ("psl_llm_test_" + std::to_string(getpid()) + "_" + std::to_string(std::random_device{}()));
    fs::remove_all(path_);
    fs::create_directories(path_);
  }
  ~TempDir() { fs::remove_all(path_); }
  const fs::path& path() const { return path_; }

 private:
  fs::path path_;
};

llm::CompletionRequest Request(std::string prompt, std::string model = "gpt-4", double temperature = 0) {
  llm::CompletionRequest r;
  r.model = std::move(model);
  r.temperature = temperature;
  r.system = "You are a helpful assistant.";
  r.prompt = std::move(prompt);
  return r;
}

TEST(ResponseStore, KeyIsSha256HexAndCoversModelTemperatureSystemPrompt) {
  const auto base = Request("plan it");
  const std::string key = llm::ResponseStore::Key(base);
  EXPECT_EQ(key.size(), 64u);
  EXPECT_EQ(key.find_first_not_of("0123456789abcdef"), std::string::npos);
  EXPECT_EQ(llm::ResponseStore::Key(Request("plan it")), key);
  EXPECT_NE(llm::ResponseStore::Key(Request("plan it", "gpt-4o")), key);
  EXPECT_NE(llm::ResponseStore::Key(Request("plan it", "gpt-4", 0.7)), key);
  EXPECT_NE(llm::ResponseStore::Key(Request("plan it.")), key);
  auto other_system = base;
  other_system.system = "";
  EXPECT_NE(llm::ResponseStore::Key(other_system), key);
  auto longer = base;
  longer.max_tokens = 100;  // an answer limit is not part of what was asked
  EXPECT_EQ(llm::ResponseStore::Key(longer), key);
}

TEST(ResponseStore, ShippedStoreHoldsThePaperAnswers) {
  const llm::ResponseStore store(llm::DefaultStoreDir());
  EXPECT_GE(store.size(), 23u);
}

TEST(RecordedBackend, MissNamesKeyModelAndHowToRecord) {
  TempDir dir;
  const llm::ResponseStore store(dir.path());
  llm::RecordedBackend backend(&store);
  const auto request = Request("a prompt nobody recorded", "my-model");
  const llm::Completion c = backend.Complete(request);
  EXPECT_EQ(c.status, llm::CompletionStatus::kNotRecorded);
  EXPECT_NE(c.error.find(llm::ResponseStore::Key(request)), std::string::npos) << c.error;
  EXPECT_NE(c.error.find("'my-model'"), std::string::npos) << c.error;
  EXPECT_NE(c.error.find("llm.record=true"), std::string::npos) << c.error;
  EXPECT_NE(c.error.find("llm.backend=openai"), std::string::npos) << c.error;
}

TEST(RecordingBackend, StoresLiveAnswersSoARecordedBackendFindsThemAfterReload) {
  TempDir dir;
  int live_calls = 0;
  llm::FunctionBackend live([&](const llm::CompletionRequest& r) {
    ++live_calls;
    llm::Completion c;
    c.text = "[(\"can\", \"grasp\")] for " + r.prompt;
    return c;
  });
  {
    llm::ResponseStore store(dir.path());
    llm::RecordingBackend recording(&live, &store, "http://127.0.0.1:1/v1/chat/completions");
    ASSERT_TRUE(recording.Complete(Request("first")));
    ASSERT_TRUE(recording.Complete(Request("first")));  // re-recording replaces, never duplicates
    EXPECT_EQ(store.size(), 1u);
  }
  EXPECT_EQ(live_calls, 2);
  const llm::ResponseStore reloaded(dir.path());
  EXPECT_EQ(reloaded.size(), 1u);
  llm::RecordedBackend recorded(&reloaded);
  const llm::Completion c = recorded.Complete(Request("first"));
  ASSERT_TRUE(c) << c.error;
  EXPECT_EQ(c.text, "[(\"can\", \"grasp\")] for first");
  EXPECT_NE(reloaded.Find(Request("first"))->source.find("127.0.0.1"), std::string::npos);
}

TEST(RecordingBackend, FailedLiveAnswersAreNotStored) {
  TempDir dir;
  llm::FunctionBackend live([](const llm::CompletionRequest&) {
    llm::Completion c;
    c.status = llm::CompletionStatus::kServerError;
    c.error = "HTTP 500";
    return c;
  });
  llm::ResponseStore store(dir.path());
  llm::RecordingBackend recording(&live, &store, "test");
  EXPECT_EQ(recording.Complete(Request("x")).status, llm::CompletionStatus::kServerError);
  EXPECT_EQ(store.size(), 0u);
}

void WriteFile(const fs::path& path, const std::string& text) {
  fs::create_directories(path.parent_path());
  std::ofstream(path) << text;
}

TEST(ResponseStore, MalformedEntryIsAnErrorNamingTheFile) {
  TempDir dir;
  WriteFile(dir.path() / "gpt-4" / "broken.json", "{\"model\": \"gpt-4\", \"temperature\": 0}");
  try {
    llm::ResponseStore store(dir.path());
    FAIL() << "expected std::logic_error";
  } catch (const std::logic_error& e) {
    EXPECT_NE(std::string(e.what()).find("broken.json"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("'system'"), std::string::npos) << e.what();
  }
  WriteFile(dir.path() / "gpt-4" / "broken.json", "not json");
  EXPECT_THROW(llm::ResponseStore{dir.path()}, std::logic_error);
}

TEST(ResponseStore, TwoDifferentAnswersToOneRequestAreAnError) {
  TempDir dir;
  const std::string entry = R"({"model": "gpt-4", "temperature": 0, "system": "", "prompt": "p", "response": ")";
  WriteFile(dir.path() / "a.json", entry + "one\"}");
  WriteFile(dir.path() / "b.json", entry + "two\"}");
  EXPECT_THROW(llm::ResponseStore{dir.path()}, std::logic_error);
}

TEST(LlmConfig, DeclaresEveryKeyAndBuildsTheDefaultRecordedBackend) {
  test_params::ExpectDeclaredOnce(llm::LlmParamTable(), llm::LlmParams());
  const harness::ParamSet values = test_params::Defaults(llm::LlmParams());
  for (const char* key : {"llm.backend", "llm.model", "llm.temperature", "llm.base_url", "llm.api_key_env",
                          "llm.timeout_s", "llm.retries", "llm.record", "llm.store"}) {
    EXPECT_TRUE(values.Has(key)) << key;
  }
  const llm::LlmConfig config = llm::LlmConfigFromParams(values);
  EXPECT_EQ(config.backend, llm::BackendKind::kRecorded);
  EXPECT_EQ(values.GetString("llm.backend"), "recorded");
  EXPECT_EQ(config.model, "gpt-4");
  EXPECT_EQ(config.temperature, 0.0);
  EXPECT_FALSE(config.record);
  EXPECT_NE(llm::MakeBackend(config), nullptr);
}

TEST(LlmConfig, RecordWithoutALiveBackendIsAnError) {
  llm::LlmConfig config;
  config.record = true;
  EXPECT_THROW(llm::MakeBackend(config), std::logic_error);
}

TEST(LlmConfig, AnUnknownBackendIsRejectedWhenTheConfigIsRead) {
  harness::ParamSet values = test_params::Defaults(llm::LlmParams());
  values.Set("llm.backend", std::string("claude-direct"));
  try {
    llm::LlmConfigFromParams(values);
    FAIL() << "no throw";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "llm.backend 'claude-direct' is unknown; valid: recorded, openai");
  }
  values.Set("llm.backend", std::string("openai"));
  EXPECT_EQ(llm::LlmConfigFromParams(values).backend, llm::BackendKind::kOpenAi);
}

}  // namespace
