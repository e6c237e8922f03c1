// The https path: a loopback httplib::SSLServer with a self-signed certificate made here (OpenSSL), which the
// backend trusts through OpenAiConfig::ca_cert_path, and refuses without it.
#include "methods/llm/openai_backend.h"

#include <gtest/gtest.h>
#include <httplib.h>
#include <openssl/evp.h>
#include <openssl/pem.h>
#include <openssl/x509.h>
#include <openssl/x509v3.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <random>
#include <thread>
#include <unistd.h>

namespace {

// A self-signed certificate for 127.0.0.1 and its key.
struct SelfSigned {
  std::unique_ptr<EVP_PKEY, decltype(&EVP_PKEY_free)> key{nullptr, EVP_PKEY_free};
  std::unique_ptr<X509, decltype(&X509_free)> cert{nullptr, X509_free};
};

void AddExtension(X509* cert, int nid, const char* value) {
  X509V3_CTX ctx;
  X509V3_set_ctx_nodb(&ctx);
  X509V3_set_ctx(&ctx, cert, cert, nullptr, nullptr, 0);
  X509_EXTENSION* ext = X509V3_EXT_conf_nid(nullptr, &ctx, nid, value);
  ASSERT_NE(ext, nullptr);
  X509_add_ext(cert, ext, -1);
  X509_EXTENSION_free(ext);
}

SelfSigned MakeCertificate() {
  SelfSigned s;
  s.key.reset(EVP_RSA_gen(2048));
  s.cert.reset(X509_new());
  X509* c = s.cert.get();
  X509_set_version(c, 2);
  ASN1_INTEGER_set(X509_get_serialNumber(c), 1);
  X509_gmtime_adj(X509_getm_notBefore(c), -60);
  X509_gmtime_adj(X509_getm_notAfter(c), 3600);
  X509_set_pubkey(c, s.key.get());
  X509_NAME* name = X509_get_subject_name(c);
  X509_NAME_add_entry_by_txt(name, "CN", MBSTRING_ASC, reinterpret_cast<const unsigned char*>("127.0.0.1"), -1, -1, 0);
  X509_set_issuer_name(c, name);
  AddExtension(c, NID_subject_alt_name, "IP:127.0.0.1");
  AddExtension(c, NID_basic_constraints, "critical,CA:TRUE");
  X509_sign(c, s.key.get(), EVP_sha256());
  return s;
}

class HttpsChatServer {
 public:
  HttpsChatServer(X509* cert, EVP_PKEY* key) : server_(cert, key) {
    server_.Post("/v1/chat/completions", [](const httplib::Request&, httplib::Response& res) {
      res.set_content(R"({"choices": [{"message": {"role": "assistant", "content": "[(\"can\", \"grasp\")]"}}]})",
                      "application/json");
    });
    port_ = server_.bind_to_any_port("127.0.0.1");
    thread_ = std::thread([this] { server_.listen_after_bind(); });
    while (!server_.is_running()) std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  ~HttpsChatServer() {
    server_.stop();
    thread_.join();
  }
  std::string base_url() const { return "https://127.0.0.1:" + std::to_string(port_) + "/v1"; }

 private:
  httplib::SSLServer server_;
  int port_ = 0;
  std::thread thread_;
};

TEST(OpenAiHttps, TrustedCertificateGetsTheAnswerAndAnUntrustedOneIsRefused) {
  const SelfSigned tls = MakeCertificate();
  const auto pem = std::filesystem::temp_directory_path() / ("psl_llm_ca_" + std::to_string(getpid()) + "_" +
                                                        std::to_string(std::random_device{}()) + ".pem");
  {
    FILE* f = std::fopen(pem.c_str(), "w");
    ASSERT_NE(f, nullptr);
    PEM_write_X509(f, tls.cert.get());
    std::fclose(f);
  }
  HttpsChatServer server(tls.cert.get(), tls.key.get());
  llm::CompletionRequest request;
  request.prompt = "can goes into bin 1.";

  llm::OpenAiConfig config;
  config.base_url = server.base_url();
  config.api_key_env = "";
  config.timeout_s = 5;
  config.retries = 0;
  config.ca_cert_path = pem.string();
  const llm::Completion trusted = llm::OpenAiBackend(config).Complete(request);
  EXPECT_TRUE(trusted) << trusted.error;
  EXPECT_EQ(trusted.text, "[(\"can\", \"grasp\")]");

  config.ca_cert_path.clear();  // the system store does not know this certificate
  const llm::Completion untrusted = llm::OpenAiBackend(config).Complete(request);
  EXPECT_EQ(untrusted.status, llm::CompletionStatus::kConnectionFailed);
  EXPECT_NE(untrusted.error.find("SSL"), std::string::npos) << untrusted.error;
  std::filesystem::remove(pem);
}

}  // namespace
