#include "methods/rl/schedule.h"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <sstream>
#include <stdexcept>
#include <vector>

namespace methods::rl {
namespace {

[[noreturn]] void Bad(const std::string& text, const std::string& why) {
  throw std::invalid_argument(fmt::format(
      "schedule '{}': {} (accepted: a number, linear(init,final,duration), "
      "step_linear(init,final1,duration1,final2,duration2); a duration in agent steps or as a share of the "
      "planned agent steps, e.g. 50%)",
      text, why));
}

// "name(a,b,c)" -> {a, b, c}; checks the name and the argument count. An argument "p%" becomes p/100 of
// planned_steps (durations only: the caller says which arguments may be shares).
std::vector<double> Args(const std::string& text, const std::string& body, size_t want, int64_t planned_steps = 0,
                         const std::vector<size_t>& durations = {}) {
  std::vector<double> out;
  std::stringstream ss(body);
  std::string item;
  while (std::getline(ss, item, ',')) {
    if (!item.empty() && item.back() == '%') {
      if (std::find(durations.begin(), durations.end(), out.size()) == durations.end())
        Bad(text, fmt::format("'{}': only a duration may be a share of the budget", item));
      if (planned_steps <= 0) Bad(text, fmt::format("'{}' needs the cell's planned agent steps, unknown here", item));
      item.pop_back();
      out.push_back(Args(text, item, 1)[0] / 100.0 * static_cast<double>(planned_steps));
      continue;
    }
    size_t used = 0;
    double v = 0;
    try {
      v = std::stod(item, &used);
    } catch (const std::exception&) {
      Bad(text, fmt::format("'{}' is not a number", item));
    }
    if (item.find_first_not_of(" \t", used) != std::string::npos) Bad(text, fmt::format("'{}' is not a number", item));
    out.push_back(v);
  }
  if (out.size() != want) Bad(text, fmt::format("expected {} arguments, got {}", want, out.size()));
  return out;
}

double Lerp(double a, double b, int64_t step, int64_t duration) {
  const double m = std::clamp(static_cast<double>(step) / static_cast<double>(duration), 0.0, 1.0);
  return (1.0 - m) * a + m * b;
}

}  // namespace

double Schedule::At(int64_t step) const {
  if (duration1 <= 0) return init;
  if (step <= duration1 || duration2 <= 0) return Lerp(init, final1, step, duration1);
  return Lerp(final1, final2, step - duration1, duration2);
}

Schedule ParseSchedule(const std::string& text, int64_t planned_steps) {
  std::string t;
  for (char c : text)
    if (!std::isspace(static_cast<unsigned char>(c))) t += c;
  const size_t open = t.find('(');
  Schedule s;
  if (open == std::string::npos) {
    s.init = Args(text, t, 1)[0];
    return s;
  }
  if (t.back() != ')') Bad(text, "missing ')'");
  const std::string name = t.substr(0, open), body = t.substr(open + 1, t.size() - open - 2);
  if (name == "linear") {
    const auto a = Args(text, body, 3, planned_steps, {2});
    if (a[2] < 1) Bad(text, "duration must be at least one agent step");
    s = {a[0], a[1], static_cast<int64_t>(a[2]), a[1], 0};
  } else if (name == "step_linear") {
    const auto a = Args(text, body, 5, planned_steps, {2, 4});
    if (a[2] < 1 || a[4] < 1) Bad(text, "durations must be at least one agent step");
    s = {a[0], a[1], static_cast<int64_t>(a[2]), a[3], static_cast<int64_t>(a[4])};
  } else {
    Bad(text, fmt::format("unknown schedule '{}'", name));
  }
  return s;
}

}  // namespace methods::rl
