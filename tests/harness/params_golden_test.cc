// `psl-harness params NAME` of every registered method, and `params budget`, against the outputs recorded in
// tests/harness/golden/params/. Every declared parameter (name, type, default, range, choices, doc) is part of
// the cell ids of its method, so a change here changes the ids of stored results: make it only on purpose, then
// record the new output with `build/psl-harness params NAME > tests/harness/golden/params/NAME.txt`.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>

#include "methods/method.h"

namespace {

namespace fs = std::filesystem;

const fs::path kGoldenDir = fs::path(PSL_SOURCE_DIR) / "tests" / "harness" / "golden" / "params";

// Stdout of `psl-harness params NAME`; fails the test on a non-zero exit.
std::string ParamsOutput(const std::string& name) {
  const std::string command = std::string(PSL_HARNESS_BIN) + " params " + name;
  FILE* pipe = popen(command.c_str(), "r");
  if (!pipe) ADD_FAILURE() << "cannot run " << command;
  if (!pipe) return "";
  std::string out;
  char buf[4096];
  for (size_t n; (n = fread(buf, 1, sizeof buf, pipe)) > 0;) out.append(buf, n);
  EXPECT_EQ(pclose(pipe), 0) << command;
  return out;
}

std::string Golden(const std::string& name) {
  std::ifstream in(kGoldenDir / (name + ".txt"));
  if (!in) ADD_FAILURE() << "no golden " << (kGoldenDir / (name + ".txt")).string() << "; record it with "
                         << "`build/psl-harness params " << name << " > tests/harness/golden/params/" << name << ".txt`";
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

TEST(ParamsGolden, EveryMethodDeclaresTheRecordedParameters) {
  for (const methods::MethodInfo& m : methods::Methods()) EXPECT_EQ(ParamsOutput(m.name), Golden(m.name)) << m.name;
}

TEST(ParamsGolden, TheBudgetKeysAreTheRecordedOnes) { EXPECT_EQ(ParamsOutput("budget"), Golden("budget")); }

TEST(ParamsGolden, EveryGoldenIsARegisteredMethod) {
  std::set<std::string> names = {"budget"};
  for (const methods::MethodInfo& m : methods::Methods()) names.insert(m.name);
  for (const fs::directory_entry& e : fs::directory_iterator(kGoldenDir))
    EXPECT_TRUE(names.count(e.path().stem().string())) << e.path().string() << " names no registered method";
}

}  // namespace
