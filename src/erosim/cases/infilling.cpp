#include "erosim/cases/infilling.hpp"

#include <fmt/format.h>

#include <string>

#include "erosim/core/csv.hpp"

namespace erosim::cases {

RecedingHydrograph default_receding_hydrograph() {
  RecedingHydrograph h;
  for (int k = 0; k <= 6; ++k) {
    h.time_s.push_back(2.0 * 3600.0 * k);
    h.velocity_m_per_s.push_back(2.0 - 0.25 * k);
  }
  return h;
}

namespace {

/// The time column of a hydrograph given with its unit in the name, and its factor to seconds.
struct TimeColumn {
  const char* name;
  double to_seconds;
};
constexpr TimeColumn kTimeColumns[] = {{"time_h", 3600.0}, {"time_min", 60.0}, {"time_s", 1.0}};

void check_hydrograph(const RecedingHydrograph& h,
                      const std::function<core::InputError(const std::string& key, std::size_t row,
                                                           std::string found, std::string expected)>& error,
                      const std::string& time_key, double to_seconds) {
  if (h.time_s.size() != h.velocity_m_per_s.size())
    throw error("velocity_m_per_s", 0,
                fmt::format("{} velocities for {} times", h.velocity_m_per_s.size(), h.time_s.size()),
                "one velocity per time");
  if (h.time_s.size() < 2)
    throw error(time_key, 0, fmt::format("{} time(s)", h.time_s.size()), "at least two times");
  for (std::size_t i = 0; i < h.time_s.size(); ++i) {
    if (i > 0 && !(h.time_s[i] > h.time_s[i - 1]))
      throw error(time_key, i,
                  fmt::format("{} after {} (position {})", core::format_number(h.time_s[i] / to_seconds),
                              core::format_number(h.time_s[i - 1] / to_seconds), i + 1),
                  "times that increase");
    if (!(h.velocity_m_per_s[i] > 0))
      throw error("velocity_m_per_s", i, fmt::format("{} m/s at position {}", h.velocity_m_per_s[i], i + 1),
                  "velocities > 0 m/s");
  }
}

}  // namespace

RecedingHydrograph read_receding_hydrograph(const core::Section& root) {
  const auto s = root.maybe_section("hydrograph");
  if (!s) return default_receding_hydrograph();
  RecedingHydrograph h;
  if (s->has("file")) {
    const auto file = s->get_file("file");
    const core::CsvTable t = core::CsvTable::read(file);
    const TimeColumn* tc = nullptr;
    for (const auto& c : kTimeColumns)
      if (t.has_column(c.name)) tc = &c;
    if (!tc)
      throw s->error("file", core::join(t.columns()) + " in " + file.string(),
                     "columns time_h (or time_min, time_s) and velocity_m_per_s");
    for (double v : t.column(tc->name)) h.time_s.push_back(v * tc->to_seconds);
    h.velocity_m_per_s = t.column("velocity_m_per_s");
    check_hydrograph(
        h,
        [&](const std::string& key, std::size_t row, std::string found, std::string expected) {
          return t.error_at(row, key == "velocity_m_per_s" ? "velocity_m_per_s" : tc->name, std::move(found),
                            std::move(expected));
        },
        tc->name, tc->to_seconds);
    return h;
  }
  const TimeColumn* tc = nullptr;
  for (const auto& c : kTimeColumns)
    if (s->has(c.name)) tc = &c;
  if (!tc)
    throw s->error("time_h", "no times", "time_h (or time_min, time_s) with velocity_m_per_s, or file");
  for (double v : s->get_doubles(tc->name)) h.time_s.push_back(v * tc->to_seconds);
  h.velocity_m_per_s = s->get_doubles("velocity_m_per_s");
  check_hydrograph(
      h,
      [&](const std::string& key, std::size_t, std::string found, std::string expected) {
        return s->error(key, std::move(found), std::move(expected));
      },
      tc->name, tc->to_seconds);
  return h;
}

std::vector<double> node_durations(const std::vector<double>& t) {
  std::vector<double> w(t.size(), 0.0);
  for (std::size_t i = 0; i + 1 < t.size(); ++i) {
    const double half = 0.5 * (t[i + 1] - t[i]);
    w[i] += half;
    w[i + 1] += half;
  }
  return w;
}

std::vector<double> cumulative_mass(const std::vector<double>& t, const std::vector<double>& rate) {
  std::vector<double> m(t.size(), 0.0);
  for (std::size_t i = 0; i + 1 < t.size(); ++i)
    m[i + 1] = m[i] + 0.5 * (rate[i] + rate[i + 1]) * (t[i + 1] - t[i]);
  return m;
}

}  // namespace erosim::cases
