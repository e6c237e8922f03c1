// The ParamTable mechanism on a toy config: the specs it produces, reading and writing values, enum names, and the
// declaration errors it catches.
#include "harness/api/param_table.h"

#include <gtest/gtest.h>

#include <stdexcept>

#include "tests/harness/param_table_checks.h"

namespace harness {
namespace {

enum class Mode { kFast, kSlow, kOff };
inline constexpr EnumName<Mode> kModeNames[] = {{Mode::kFast, "fast"}, {Mode::kSlow, "slow"}, {Mode::kOff, "off"}};

struct ToyConfig {
  int steps = 25;
  int64_t budget = 1'000'000'000'000;
  double sigma = 0.5;
  bool plan = true;
  std::string model = "gpt-4";
  Mode mode = Mode::kSlow;
  bool operator==(const ToyConfig&) const = default;
};

const ParamTable<ToyConfig>& ToyTable() {
  using C = ToyConfig;
  static const auto table = ParamTable<C>("toy.")
                                .Int(PSL_FIELD(C, steps), 1, 100, "steps per stage")
                                .Int(PSL_FIELD(C, budget), 0, std::nullopt, "a large count")
                                .Float(PSL_FIELD(C, sigma), 0.0, 1.0, "noise, m")
                                .Bool(PSL_FIELD(C, plan), "plan a path")
                                .String(PSL_FIELD(C, model), "model name")
                                .Enum(PSL_FIELD(C, mode), kModeNames, "how to run");
  return table;
}

TEST(ParamTable, ProducesTheSpecsTheBuildersMake) {
  const std::vector<ParamSpec> specs = ToyTable().Specs();
  ASSERT_EQ(specs.size(), 6u);
  auto same = [](const ParamSpec& a, const ParamSpec& b) {
    EXPECT_EQ(a.name, b.name);
    EXPECT_EQ(a.type, b.type) << a.name;
    EXPECT_EQ(a.default_value, b.default_value) << a.name;
    EXPECT_EQ(a.min, b.min) << a.name;
    EXPECT_EQ(a.max, b.max) << a.name;
    EXPECT_EQ(a.choices, b.choices) << a.name;
    EXPECT_EQ(a.doc, b.doc) << a.name;
  };
  same(specs[0], IntParam("toy.steps", 25, 1, 100, "steps per stage"));
  same(specs[1], IntParam("toy.budget", 1'000'000'000'000, 0, std::nullopt, "a large count"));
  same(specs[2], FloatParam("toy.sigma", 0.5, 0.0, 1.0, "noise, m"));
  same(specs[3], BoolParam("toy.plan", true, "plan a path"));
  same(specs[4], StringParam("toy.model", "gpt-4", "model name"));
  same(specs[5], ChoiceParam("toy.mode", "slow", {"fast", "slow", "off"}, "how to run"));
  EXPECT_EQ(ToyTable().Keys(),
            (std::vector<std::string>{"toy.steps", "toy.budget", "toy.sigma", "toy.plan", "toy.model", "toy.mode"}));
}

TEST(ParamTable, DefaultsComeFromTheStructOrAGivenInstance) {
  ToyConfig other;
  other.sigma = 0.25;
  other.mode = Mode::kOff;
  const std::vector<ParamSpec> specs = ToyTable().Specs(other);
  EXPECT_EQ(specs[2].default_value, ParamValue(0.25));
  EXPECT_EQ(specs[5].default_value, ParamValue(std::string("off")));
}

TEST(ParamTable, ReadsEveryKeyAndRoundTrips) {
  EXPECT_EQ(ToyTable().Read(ToyTable().Values(ToyConfig{})), ToyConfig{});
  ToyConfig c;
  c.steps = 3;
  c.budget = 7;
  c.sigma = 0.125;
  c.plan = false;
  c.model = "local";
  c.mode = Mode::kFast;
  const ParamSet values = ToyTable().Values(c);
  EXPECT_EQ(values.GetString("toy.mode"), "fast");
  EXPECT_EQ(values.GetInt("toy.steps"), 3);
  EXPECT_EQ(ToyTable().Read(values), c);
}

TEST(ParamTable, AFloatKeyTakesAnIntValue) {
  ParamSet values = ToyTable().Values(ToyConfig{});
  values.Set("toy.sigma", int64_t{1});
  EXPECT_EQ(ToyTable().Read(values).sigma, 1.0);
}

TEST(ParamTable, ReadNamesAMissingOrMistypedKey) {
  ParamSet values = ToyTable().Values(ToyConfig{});
  std::map<std::string, ParamValue> m = values.values();
  m.erase("toy.plan");
  try {
    ToyTable().Read(ParamSet(m));
    FAIL() << "no throw";
  } catch (const std::logic_error& e) {
    EXPECT_NE(std::string(e.what()).find("'toy.plan' is not declared"), std::string::npos) << e.what();
  }
  values.Set("toy.steps", 2.5);
  try {
    ToyTable().Read(values);
    FAIL() << "no throw";
  } catch (const std::logic_error& e) {
    EXPECT_NE(std::string(e.what()).find("'toy.steps' is not a int"), std::string::npos) << e.what();
  }
}

TEST(ParamTable, AnUnknownEnumWordOrAnOutOfRangeIntIsAnError) {
  ParamSet values = ToyTable().Values(ToyConfig{});
  values.Set("toy.mode", std::string("medium"));
  try {
    ToyTable().Read(values);
    FAIL() << "no throw";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "toy.mode 'medium' is unknown; valid: fast, slow, off");
  }
  values = ToyTable().Values(ToyConfig{});
  values.Set("toy.steps", int64_t{1} << 40);
  EXPECT_THROW(ToyTable().Read(values), std::logic_error);
}

TEST(ParamTable, GetAndSetOneKey) {
  ToyConfig c;
  ToyTable().Set("toy.mode", std::string("off"), &c);
  ToyTable().Set("toy.budget", int64_t{12}, &c);
  EXPECT_EQ(c.mode, Mode::kOff);
  EXPECT_EQ(c.budget, 12);
  EXPECT_EQ(ToyTable().Get(c, "toy.mode"), ParamValue(std::string("off")));
  EXPECT_TRUE(ToyTable().Has("toy.sigma"));
  EXPECT_FALSE(ToyTable().Has("sigma"));
  EXPECT_THROW(ToyTable().Get(c, "toy.nope"), std::logic_error);
}

TEST(ParamTable, ADeclarationTwiceIsAnError) {
  ParamTable<ToyConfig> table("toy.");
  table.Int("steps", &ToyConfig::steps, 1, 100, "steps");
  EXPECT_THROW(table.Float("steps", &ToyConfig::sigma, 0, 1, "same key"), std::logic_error);
  EXPECT_THROW(table.Int("steps_again", &ToyConfig::steps, 1, 100, "same member"), std::logic_error);
  EXPECT_THROW(table.Bool("", &ToyConfig::plan, "no name"), std::logic_error);
  EXPECT_EQ(table.size(), 1u);
}

// AddedLater() marks the key declared just before it, and only that one.
TEST(ParamTable, AddedLaterMarksTheLastKey) {
  ParamTable<ToyConfig> table("toy.");
  EXPECT_THROW(table.AddedLater(), std::logic_error);  // no key yet
  table.Int("steps", &ToyConfig::steps, 1, 100, "steps").Float("sigma", &ToyConfig::sigma, 0, 1, "new").AddedLater();
  const std::vector<ParamSpec> specs = table.Specs();
  EXPECT_FALSE(specs[0].added_later);
  EXPECT_TRUE(specs[1].added_later);
  for (const ParamSpec& s : ToyTable().Specs()) EXPECT_FALSE(s.added_later) << s.name;
}

TEST(EnumNames, NameParseAndChoices) {
  EXPECT_EQ(NameOf(kModeNames, Mode::kOff), "off");
  EXPECT_EQ(FindByName(kModeNames, "fast"), Mode::kFast);
  EXPECT_EQ(FindByName(kModeNames, "Fast"), std::nullopt);
  EXPECT_EQ(ParseByName(kModeNames, "slow", "--mode"), Mode::kSlow);
  EXPECT_THROW(ParseByName(kModeNames, "x", "--mode"), std::invalid_argument);
  EXPECT_EQ(AllNames(std::span<const EnumName<Mode>>(kModeNames)), (std::vector<std::string>{"fast", "slow", "off"}));
  const EnumName<Mode> partial[] = {{Mode::kFast, "fast"}};
  EXPECT_THROW(NameOf(partial, Mode::kOff), std::logic_error);
}

struct Nested {
  int a = 0;
  std::string b;
  Mode c = Mode::kFast;
  double d = 0;
  bool e = false;
};

TEST(AggregateFieldCount, CountsTheFieldsOfAConfigStruct) {
  static_assert(AggregateFieldCount<ToyConfig>() == 6);
  static_assert(AggregateFieldCount<Nested>() == 5);
  test_params::ExpectDeclaredOnce(ToyTable(), ToyTable().Specs());
}

}  // namespace
}  // namespace harness
