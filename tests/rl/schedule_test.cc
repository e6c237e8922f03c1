#include "methods/rl/schedule.h"

#include <gtest/gtest.h>

namespace methods::rl {
namespace {

TEST(Schedule, LinearInterpolatesInAgentStepsAndHolds) {
  const Schedule s = ParseSchedule("linear(1.0, 0.1, 500000)");
  EXPECT_DOUBLE_EQ(s.At(0), 1.0);
  EXPECT_NEAR(s.At(250000), 0.55, 1e-12);
  EXPECT_NEAR(s.At(500000), 0.1, 1e-12);
  EXPECT_NEAR(s.At(900000), 0.1, 1e-12);
}

TEST(Schedule, ConstantAndStepLinear) {
  EXPECT_DOUBLE_EQ(ParseSchedule("0.2").At(12345), 0.2);
  const Schedule s = ParseSchedule("step_linear(1.0,0.5,100,0.1,100)");
  EXPECT_NEAR(s.At(50), 0.75, 1e-12);
  EXPECT_NEAR(s.At(150), 0.3, 1e-12);
  EXPECT_NEAR(s.At(1000), 0.1, 1e-12);
}

TEST(Schedule, BadTextNamesTheProblem) {
  EXPECT_THROW(
      {
        try {
          ParseSchedule("cosine(1,0,10)");
        } catch (const std::invalid_argument& e) {
          EXPECT_NE(std::string(e.what()).find("unknown schedule 'cosine'"), std::string::npos);
          throw;
        }
      },
      std::invalid_argument);
  EXPECT_THROW(ParseSchedule("linear(1,0)"), std::invalid_argument);
  EXPECT_THROW(ParseSchedule("linear(1,x,10)"), std::invalid_argument);
}

// A share of the budget: "50%" of 96000 planned agent steps is 48000, whatever the task's horizon.
TEST(Schedule, ADurationMayBeAShareOfThePlannedSteps) {
  const Schedule s = ParseSchedule("linear(1.0,0.1,50%)", 96000);
  EXPECT_EQ(s.duration1, 48000);
  EXPECT_DOUBLE_EQ(s.At(24000), 0.55);
  EXPECT_DOUBLE_EQ(s.At(96000), 0.1);
  EXPECT_EQ(ParseSchedule("step_linear(1,0.5,25%,0.1,25%)", 1000).duration2, 250);
  try {
    ParseSchedule("linear(1.0,0.1,50%)");
    FAIL() << "a share without planned steps must throw";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("planned agent steps"), std::string::npos) << e.what();
  }
  EXPECT_THROW(ParseSchedule("linear(50%,0.1,100)", 1000), std::invalid_argument);  // only durations
}

}  // namespace
}  // namespace methods::rl
