// The OpenAI-compatible backend against a real httplib::Server on 127.0.0.1 whose answers the test scripts:
// 200, 429 then 200, 500 until give-up, 4xx, malformed JSON, timeout, refused connection, record mode.
// Eigen (through envs/env.h) comes before httplib.h: httplib pulls in <resolv.h>, whose `_res` macro breaks
// Eigen's headers when they come after it.
#include "methods/plan/make.h"

#include <gtest/gtest.h>
#include <httplib.h>

#include <atomic>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <functional>
#include <mutex>
#include <nlohmann/json.hpp>
#include <random>
#include <thread>
#include <unistd.h>

#include "methods/llm/llm_config.h"
#include "methods/llm/openai_backend.h"
#include "methods/llm/recorded_backend.h"
#include "methods/llm/response_store.h"
#include "methods/plan/make.h"
#include "tests/llm/rs_fixtures.h"

namespace {

using llm::CompletionStatus;

std::string ChatAnswer(const std::string& content) {
  return nlohmann::json{{"id", "chatcmpl-test"},
                        {"object", "chat.completion"},
                        {"choices", {{{"index", 0},
                                      {"message", {{"role", "assistant"}, {"content", content}}},
                                      {"finish_reason", "stop"}}}}}
      .dump();
}

// A loopback chat server; `reply` decides each answer from the attempt number (1-based) and the request.
class ChatServer {
 public:
  using Reply = std::function<void(int attempt, const httplib::Request&, httplib::Response*)>;

  explicit ChatServer(Reply reply) : reply_(std::move(reply)) {
    server_.Post("/v1/chat/completions", [this](const httplib::Request& req, httplib::Response& res) {
      const int attempt = ++attempts_;
      {
        std::lock_guard<std::mutex> lock(mutex_);
        last_body_ = req.body;
        last_auth_ = req.get_header_value("Authorization");
      }
      reply_(attempt, req, &res);
    });
    port_ = server_.bind_to_any_port("127.0.0.1");
    thread_ = std::thread([this] { server_.listen_after_bind(); });
    while (!server_.is_running()) std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  ~ChatServer() {
    server_.stop();
    thread_.join();
  }

  std::string base_url() const { return "http://127.0.0.1:" + std::to_string(port_) + "/v1"; }
  int attempts() const { return attempts_; }
  std::string last_body() {
    std::lock_guard<std::mutex> lock(mutex_);
    return last_body_;
  }
  std::string last_auth() {
    std::lock_guard<std::mutex> lock(mutex_);
    return last_auth_;
  }

 private:
  Reply reply_;
  httplib::Server server_;
  int port_ = 0;
  std::thread thread_;
  std::atomic<int> attempts_{0};
  std::mutex mutex_;
  std::string last_body_, last_auth_;
};

llm::OpenAiConfig FastConfig(const ChatServer& server) {
  llm::OpenAiConfig c;
  c.base_url = server.base_url();
  c.api_key_env = "";  // the test server needs no key
  c.timeout_s = 5;
  c.retries = 3;
  c.backoff_s = 0.01;
  return c;
}

llm::CompletionRequest Request() {
  llm::CompletionRequest r;
  r.model = "gpt-4";
  r.temperature = 0;
  r.system = "You are a helpful assistant.";
  r.prompt = "Task description: can goes into bin 1.";
  return r;
}

TEST(OpenAiBackend, SendsAChatRequestWithTheKeyAndReturnsTheMessage) {
  ChatServer server([](int, const httplib::Request&, httplib::Response* res) {
    res->set_content(ChatAnswer("[(\"can\", \"grasp\")]"), "application/json");
  });
  setenv("PSL_TEST_LLM_KEY", "sk-test-123", 1);
  llm::OpenAiConfig config = FastConfig(server);
  config.api_key_env = "PSL_TEST_LLM_KEY";
  llm::OpenAiBackend backend(config);
  const llm::Completion c = backend.Complete(Request());
  ASSERT_TRUE(c) << c.error;
  EXPECT_EQ(c.text, "[(\"can\", \"grasp\")]");
  EXPECT_EQ(c.attempts, 1);
  EXPECT_EQ(server.last_auth(), "Bearer sk-test-123");
  const auto body = nlohmann::json::parse(server.last_body());
  EXPECT_EQ(body["model"], "gpt-4");
  EXPECT_EQ(body["temperature"], 0.0);
  ASSERT_EQ(body["messages"].size(), 2u);
  EXPECT_EQ(body["messages"][0]["role"], "system");
  EXPECT_EQ(body["messages"][1]["content"], "Task description: can goes into bin 1.");
  unsetenv("PSL_TEST_LLM_KEY");
}

TEST(OpenAiBackend, RetriesARateLimitThenSucceeds) {
  ChatServer server([](int attempt, const httplib::Request&, httplib::Response* res) {
    if (attempt == 1) {
      res->status = 429;
      res->set_header("Retry-After", "0");
      res->set_content(R"({"error": {"message": "Rate limit reached"}})", "application/json");
      return;
    }
    res->set_content(ChatAnswer("ok"), "application/json");
  });
  llm::OpenAiBackend backend(FastConfig(server));
  const llm::Completion c = backend.Complete(Request());
  ASSERT_TRUE(c) << c.error;
  EXPECT_EQ(c.attempts, 2);
  EXPECT_EQ(server.attempts(), 2);
}

TEST(OpenAiBackend, GivesUpAfterRetriesOnServerErrors) {
  ChatServer server([](int, const httplib::Request&, httplib::Response* res) {
    res->status = 500;
    res->set_content(R"({"error": {"message": "The server had an error"}})", "application/json");
  });
  llm::OpenAiConfig config = FastConfig(server);
  config.retries = 2;
  llm::OpenAiBackend backend(config);
  const llm::Completion c = backend.Complete(Request());
  EXPECT_EQ(c.status, CompletionStatus::kServerError);
  EXPECT_EQ(c.attempts, 3);
  EXPECT_EQ(server.attempts(), 3);
  EXPECT_EQ(c.http_status, 500);
  EXPECT_NE(c.error.find("The server had an error"), std::string::npos) << c.error;
  EXPECT_NE(c.error.find("gave up after 3 attempts"), std::string::npos) << c.error;
}

TEST(OpenAiBackend, ClientErrorsAreNotRetriedAndSayWhy) {
  ChatServer server([](int, const httplib::Request&, httplib::Response* res) {
    res->status = 401;
    res->set_content(R"({"error": {"message": "Incorrect API key provided"}})", "application/json");
  });
  llm::OpenAiBackend backend(FastConfig(server));
  const llm::Completion c = backend.Complete(Request());
  EXPECT_EQ(c.status, CompletionStatus::kClientError);
  EXPECT_EQ(server.attempts(), 1);
  EXPECT_NE(c.error.find("HTTP 401: Incorrect API key provided"), std::string::npos) << c.error;
  EXPECT_NE(c.error.find("llm.api_key_env"), std::string::npos) << c.error;
}

TEST(OpenAiBackend, MalformedJsonIsReportedNotRetried) {
  ChatServer server([](int, const httplib::Request&, httplib::Response* res) {
    res->set_content("{\"choices\": [ {\"message\": ", "application/json");
  });
  llm::OpenAiBackend backend(FastConfig(server));
  const llm::Completion c = backend.Complete(Request());
  EXPECT_EQ(c.status, CompletionStatus::kMalformedResponse);
  EXPECT_EQ(server.attempts(), 1);
  EXPECT_NE(c.error.find("not JSON"), std::string::npos) << c.error;
}

TEST(OpenAiBackend, JsonWithoutAMessageIsMalformed) {
  ChatServer server([](int, const httplib::Request&, httplib::Response* res) {
    res->set_content(R"({"choices": [{"index": 0, "text": "legacy completion"}]})", "application/json");
  });
  llm::OpenAiBackend backend(FastConfig(server));
  const llm::Completion c = backend.Complete(Request());
  EXPECT_EQ(c.status, CompletionStatus::kMalformedResponse);
  EXPECT_NE(c.error.find("message.content"), std::string::npos) << c.error;
}

TEST(OpenAiBackend, SlowServerTimesOut) {
  ChatServer server([](int, const httplib::Request&, httplib::Response* res) {
    std::this_thread::sleep_for(std::chrono::milliseconds(800));
    res->set_content(ChatAnswer("too late"), "application/json");
  });
  llm::OpenAiConfig config = FastConfig(server);
  config.timeout_s = 0.2;
  config.retries = 1;
  llm::OpenAiBackend backend(config);
  const llm::Completion c = backend.Complete(Request());
  EXPECT_EQ(c.status, CompletionStatus::kTimeout);
  EXPECT_EQ(c.attempts, 2);
}

TEST(OpenAiBackend, RefusedConnectionIsReportedAfterRetries) {
  std::string url;
  {
    ChatServer gone([](int, const httplib::Request&, httplib::Response*) {});
    url = gone.base_url();
  }  // stopped: nothing listens on that port any more
  llm::OpenAiConfig config;
  config.base_url = url;
  config.api_key_env = "";
  config.retries = 1;
  config.backoff_s = 0.01;
  llm::OpenAiBackend backend(config);
  const llm::Completion c = backend.Complete(Request());
  EXPECT_EQ(c.status, CompletionStatus::kConnectionFailed);
  EXPECT_EQ(c.attempts, 2);
}

TEST(OpenAiBackend, MisconfigurationThrowsAtConstruction) {
  llm::OpenAiConfig config;
  config.base_url = "api.openai.com/v1";
  config.api_key_env = "";
  EXPECT_THROW(llm::OpenAiBackend{config}, std::logic_error);
  config.base_url = "https://api.openai.com/v1";
  config.api_key_env = "PSL_TEST_SURELY_UNSET_KEY";
  unsetenv("PSL_TEST_SURELY_UNSET_KEY");
  try {
    llm::OpenAiBackend backend(config);
    FAIL() << "expected std::logic_error";
  } catch (const std::logic_error& e) {
    EXPECT_NE(std::string(e.what()).find("PSL_TEST_SURELY_UNSET_KEY"), std::string::npos) << e.what();
  }
}

TEST(OpenAiBackend, EndpointAppendsChatCompletionsToTheBasePath) {
  llm::OpenAiConfig config;
  config.api_key_env = "";
  config.base_url = "https://example.org:8443/proxy/v1/";
  EXPECT_EQ(llm::OpenAiBackend(config).endpoint(), "https://example.org:8443/proxy/v1/chat/completions");
}

TEST(RecordMode, LiveAnswersLandInTheStoreAndTheRecordedBackendServesThemOffline) {
  ChatServer server([](int, const httplib::Request&, httplib::Response* res) {
    res->set_content(ChatAnswer("[(\"red cube\", \"grasp\")]"), "application/json");
  });
  const auto dir = std::filesystem::temp_directory_path() /
                   ("psl_llm_record_" + std::to_string(getpid()) + "_" + std::to_string(std::random_device{}()));
  llm::LlmConfig config;
  config.backend = llm::BackendKind::kOpenAi;
  config.base_url = server.base_url();
  config.api_key_env = "";
  config.record = true;
  config.store = dir.string();
  envs::TaskInfo task = test_llm::LiftScene();
  task.description = "lift the cube that is red.";
  {
    auto live = llm::MakeBackend(config);
    const auto plan = methods::plan::MakePlan(task, methods::plan::PlanConfig(), *live);
    ASSERT_TRUE(plan) << plan.error;
    EXPECT_EQ(plan.steps.size(), 1u);
  }
  config.backend = llm::BackendKind::kRecorded;
  config.record = false;
  auto offline = llm::MakeBackend(config);
  const auto replay = methods::plan::MakePlan(task, methods::plan::PlanConfig(), *offline);
  ASSERT_TRUE(replay) << replay.error;
  EXPECT_EQ(replay.steps[0].region, "red cube");
  EXPECT_EQ(server.attempts(), 1);  // the replay did not touch the server
  std::filesystem::remove_all(dir);
}

}  // namespace
