#include "run_plan.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>

#include <nlohmann/json.hpp>

#include "mcid/core/random.hpp"

namespace mcid::cli {

namespace {

/// 64-bit FNV-1a: a stable hash of a study name across platforms and runs.
std::uint64_t stableHash(const std::string& text) {
  std::uint64_t h = 1469598103934665603ULL;
  for (const unsigned char c : text) h = (h ^ c) * 1099511628211ULL;
  return h;
}

/// Uniform in [lo, hi) (mcid/core/random.hpp: the same numbers with every standard library).
double draw(std::mt19937_64& rng, const config::DrawRange& r) {
  if (r.fixed()) return r.lo;
  return uniformReal(rng, r.lo, r.hi);
}

std::string formatNumber(double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.10g", v);
  return buffer;
}

}  // namespace

std::string DrawnPush::argument() const {
  const double a = direction_deg * M_PI / 180.0;
  auto component = [](double v) {  // 1e-6 N: cos 90° is not exactly 0
    return formatNumber(std::round(v * 1e6) / 1e6 + 0.0);
  };
  return link + "," + formatNumber(start) + "," + formatNumber(duration) + "," +
         component(magnitude * std::cos(a)) + "," + component(magnitude * std::sin(a)) + ",0";
}

std::vector<RunSpec> expandCampaign(const config::Campaign& campaign, const std::string& out_dir) {
  const std::string root = std::filesystem::absolute(out_dir).lexically_normal().string();
  std::vector<RunSpec> runs;
  for (const auto& study : campaign.studies) {
    // The crossed grid, first axis slowest.
    std::vector<std::vector<const config::GridValue*>> conditions{{}};
    for (const auto& axis : study.grid) {
      std::vector<std::vector<const config::GridValue*>> crossed;
      for (const auto& prefix : conditions)
        for (const auto& value : axis.values) {
          crossed.push_back(prefix);
          crossed.back().push_back(&value);
        }
      conditions = std::move(crossed);
    }
    for (std::size_t c = 0; c < conditions.size(); ++c) {
      std::string label;
      std::vector<std::string> sets = study.sets;
      for (const auto* value : conditions[c]) {
        label += (label.empty() ? "" : " ") + value->label;
        sets.insert(sets.end(), value->sets.begin(), value->sets.end());
      }
      for (const std::uint64_t seed : study.seeds) {
        RunSpec r;
        char tail[48];
        std::snprintf(tail, sizeof tail, "c%02zu/s%04llu", c,
                      static_cast<unsigned long long>(seed));
        r.id = study.name + "/" + tail;
        r.study = study.name;
        r.condition = static_cast<int>(c);
        r.condition_label = label.empty() ? "baseline" : label;
        r.scenario = study.scenario;
        r.seed = seed;
        r.duration = study.duration;
        r.sets = sets;
        for (std::size_t k = 0; k < study.pushes.size(); ++k) {
          const config::PushSpec& p = study.pushes[k];
          std::seed_seq seq{static_cast<std::uint32_t>(stableHash(study.name)),
                            static_cast<std::uint32_t>(stableHash(study.name) >> 32),
                            static_cast<std::uint32_t>(seed),
                            static_cast<std::uint32_t>(seed >> 32), static_cast<std::uint32_t>(k)};
          std::mt19937_64 rng(seq);
          DrawnPush d;
          d.link = p.links[static_cast<std::size_t>(rng() % p.links.size())];
          // Rounded to what a run can tell apart: 1 ms, 0.1°, 0.1 N.
          d.start = std::round(draw(rng, p.time) * 1e3) / 1e3;
          d.duration = std::max(1e-3, std::round(draw(rng, p.duration) * 1e3) / 1e3);
          d.direction_deg = std::round(draw(rng, p.direction_deg) * 10.0) / 10.0;
          d.magnitude = std::round(draw(rng, p.magnitude) * 10.0) / 10.0;
          r.pushes.push_back(d);
        }
        r.out_dir = root + "/runs/" + r.id;
        runs.push_back(std::move(r));
      }
    }
  }
  return runs;
}

std::string shellQuote(const std::string& text) {
  std::string out = "'";
  for (const char c : text) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

std::string commandLine(const RunSpec& run, const std::string& mcid) {
  std::ostringstream cmd;
  cmd << "mkdir -p " << shellQuote(run.out_dir) << " && exec " << shellQuote(mcid) << " run "
      << shellQuote(run.scenario) << " --out " << shellQuote(run.out_dir) << " --seed " << run.seed;
  if (run.duration) cmd << " --duration " << formatNumber(*run.duration);
  for (const auto& s : run.sets) cmd << " --set " << shellQuote(s);
  for (const auto& p : run.pushes) cmd << " --push " << shellQuote(p.argument());
  if (!run.keep_log && !run.plot) cmd << " --no-log";
  if (run.plot) cmd << " --plot";
  cmd << " > " << shellQuote(run.out_dir + "/run.log") << " 2>&1";
  return cmd.str();
}

bool runFinished(const RunSpec& run) {
  std::ifstream in(run.out_dir + "/summary.json");
  if (!in) return false;
  try {
    const nlohmann::json j = nlohmann::json::parse(in);
    return j.is_object() && j.contains("success");
  } catch (const std::exception&) {
    return false;
  }
}

}  // namespace mcid::cli
