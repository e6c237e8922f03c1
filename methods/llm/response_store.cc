#include "methods/llm/response_store.h"

#include <fmt/format.h>
#include <openssl/evp.h>

#include <cctype>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>
#include <system_error>

namespace llm {
namespace {

std::string Sha256Hex(const std::string& bytes) {
  unsigned char digest[EVP_MAX_MD_SIZE];
  unsigned int length = 0;
  if (EVP_Digest(bytes.data(), bytes.size(), digest, &length, EVP_sha256(), nullptr) != 1) {
    throw std::runtime_error("OpenSSL EVP_Digest(sha256) failed");
  }
  std::string hex;
  for (unsigned int i = 0; i < length; ++i) hex += fmt::format("{:02x}", digest[i]);
  return hex;
}

// A model name as a folder name: "meta-llama/Llama-3" -> "meta-llama_Llama-3".
std::string FolderName(const std::string& model) {
  std::string out;
  for (char c : model) out += (std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '.') ? c : '_';
  return out.empty() ? "_" : out;
}

std::string RequiredString(const nlohmann::json& entry, const char* field, const std::filesystem::path& path) {
  if (!entry.contains(field) || !entry[field].is_string()) {
    throw std::logic_error(fmt::format("recorded LLM answer {}: field '{}' is missing or not a string "
                                       "(an entry holds model, temperature, system, prompt, response, source)",
                                       path.string(), field));
  }
  return entry[field].get<std::string>();
}

}  // namespace

std::filesystem::path DefaultStoreDir() { return std::filesystem::path(PSL_SOURCE_DIR) / "prompts" / "recorded"; }

ResponseStore::ResponseStore(std::filesystem::path dir) : dir_(std::move(dir)) {
  std::error_code ec;
  if (!std::filesystem::exists(dir_, ec)) return;
  for (const auto& item : std::filesystem::recursive_directory_iterator(dir_)) {
    if (item.is_regular_file() && item.path().extension() == ".json") LoadFile(item.path());
  }
}

std::string ResponseStore::Key(const CompletionRequest& request) {
  const nlohmann::json canonical = nlohmann::json::array(
      {request.model, request.temperature, request.system, request.prompt});
  return Sha256Hex(canonical.dump());
}

void ResponseStore::LoadFile(const std::filesystem::path& path) {
  std::ifstream in(path);
  nlohmann::json entry = nlohmann::json::parse(in, nullptr, /*allow_exceptions=*/false);
  if (entry.is_discarded() || !entry.is_object()) {
    throw std::logic_error(fmt::format("recorded LLM answer {} is not a JSON object", path.string()));
  }
  if (!entry.contains("temperature") || !entry["temperature"].is_number()) {
    throw std::logic_error(fmt::format("recorded LLM answer {}: 'temperature' is missing or not a number", path.string()));
  }
  CompletionRequest request;
  request.model = RequiredString(entry, "model", path);
  request.temperature = entry["temperature"].get<double>();
  request.system = RequiredString(entry, "system", path);
  request.prompt = RequiredString(entry, "prompt", path);
  StoredResponse stored{Key(request), request.model, request.temperature, RequiredString(entry, "response", path),
                        entry.value("source", std::string()), path};
  auto [it, inserted] = by_key_.emplace(stored.key, stored);
  if (!inserted && it->second.response != stored.response) {
    throw std::logic_error(fmt::format("recorded LLM answers {} and {} answer the same request (key {}) "
                                       "differently; delete one of them",
                                       it->second.path.string(), path.string(), stored.key));
  }
}

const StoredResponse* ResponseStore::Find(const CompletionRequest& request) const {
  auto it = by_key_.find(Key(request));
  return it == by_key_.end() ? nullptr : &it->second;
}

const StoredResponse& ResponseStore::Put(const CompletionRequest& request, const std::string& response,
                                         const std::string& source) {
  const std::string key = Key(request);
  // A new answer to a request already stored replaces it in the same file, so the store never holds two.
  auto existing = by_key_.find(key);
  const std::filesystem::path path = existing != by_key_.end()
                                         ? existing->second.path
                                         : dir_ / FolderName(request.model) / (key + ".json");
  std::filesystem::create_directories(path.parent_path());
  const nlohmann::json entry = {{"model", request.model}, {"temperature", request.temperature},
                                {"system", request.system}, {"prompt", request.prompt},
                                {"response", response},     {"source", source}};
  // Write a temporary file and rename it, so a concurrent reader never sees half an entry.
  const std::filesystem::path tmp = path.string() + ".tmp";
  {
    std::ofstream out(tmp);
    out << entry.dump(2) << "\n";
    if (!out) throw std::runtime_error(fmt::format("cannot write recorded LLM answer {}", tmp.string()));
  }
  std::filesystem::rename(tmp, path);
  StoredResponse stored{key, request.model, request.temperature, response, source, path};
  return by_key_.insert_or_assign(key, std::move(stored)).first->second;
}

}  // namespace llm
