#include "tools/hoopsim/sweep.hpp"

#include <fmt/format.h>

#include <charconv>
#include <cmath>
#include <optional>

namespace hoop::tools {

namespace {

std::optional<double> number(std::string_view s) {
  double x = 0.0;
  if (!s.empty() && s.front() == '+') s.remove_prefix(1);
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), x);
  if (s.empty() || ec != std::errc() || end != s.data() + s.size() || !std::isfinite(x)) {
    return std::nullopt;
  }
  return x;
}

}  // namespace

double SweepSpec::value(int i) const {
  // Both ends exactly, whatever the rounding of the step.
  if (i == steps - 1) return to;
  return from + (to - from) * static_cast<double>(i) / static_cast<double>(steps - 1);
}

Result<SweepSpec> parse_sweep(std::string_view text) {
  const std::string quoted = "--sweep '" + std::string(text) + "': ";
  auto fail = [&](const std::string& why) { return Result<SweepSpec>(Error{quoted + why}); };
  const std::size_t eq = text.find('=');
  if (eq == std::string_view::npos) return fail("expected KEY=FROM:TO:STEPS, found no '='");
  SweepSpec spec;
  spec.key = std::string(text.substr(0, eq));
  if (spec.key.empty()) return fail("expected KEY=FROM:TO:STEPS, found no key before '='");
  const std::string_view range = text.substr(eq + 1);
  const std::size_t c1 = range.find(':');
  const std::size_t c2 = c1 == std::string_view::npos ? c1 : range.find(':', c1 + 1);
  if (c2 == std::string_view::npos || range.find(':', c2 + 1) != std::string_view::npos) {
    return fail("expected FROM:TO:STEPS after '=', found '" + std::string(range) + "'");
  }
  const std::string_view from = range.substr(0, c1), to = range.substr(c1 + 1, c2 - c1 - 1);
  const std::string_view steps = range.substr(c2 + 1);
  const auto f = number(from), t = number(to);
  if (!f) return fail("FROM: expected a number, found '" + std::string(from) + "'");
  if (!t) return fail("TO: expected a number, found '" + std::string(to) + "'");
  int n = 0;
  const auto [end, ec] = std::from_chars(steps.data(), steps.data() + steps.size(), n);
  if (steps.empty() || ec != std::errc() || end != steps.data() + steps.size()) {
    return fail("STEPS: expected a whole number, found '" + std::string(steps) + "'");
  }
  if (n < 2 || n > SweepSpec::kMaxSteps) {
    return fail(fmt::format("STEPS: expected 2 to {} values, found {}", SweepSpec::kMaxSteps, n));
  }
  if (*f == *t) return fail("FROM and TO are the same value: nothing to sweep");
  spec.from = *f;
  spec.to = *t;
  spec.steps = n;
  return spec;
}

std::string sweep_table(const SweepSpec& spec, const std::vector<SweepRow>& rows,
                        const std::string& scenario) {
  std::string out =
      fmt::format("sweep of {} over scenario {}: {} values\n", spec.key, scenario, rows.size());
  out += fmt::format("  {:>12} {:>9} {:>15} {:>8} {:>7}\n", "value", "clean %", "mean error cm",
                     "crossed", "trials");
  for (const SweepRow& r : rows) {
    const std::string error =
        r.stats.crossed > 0 ? fmt::format("{:.1f}", r.stats.error_mean_cm) : "-";
    out += fmt::format("  {:>12.6g} {:>9.1f} {:>15} {:>8} {:>7}\n", r.value,
                       100 * r.stats.clean_rate, error, r.stats.crossed, r.stats.count);
  }
  return out;
}

}  // namespace hoop::tools
