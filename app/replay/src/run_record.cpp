#include "mcid/replay/run_record.hpp"

#include <filesystem>
#include <fstream>

#include <nlohmann/json.hpp>

#include "mcid/core/errors.hpp"

namespace mcid {

void writeRunRecord(const std::string& path, const RunRecord& r) {
  nlohmann::ordered_json j;
  j["scenario_file"] = std::filesystem::absolute(r.scenario_file).lexically_normal().string();
  j["sets"] = r.sets;
  j["pushes"] = r.pushes;
  j["seed"] = r.seed;
  j["duration"] = r.duration;
  j["log"] = r.log;
  j["log_hz"] = r.log_hz;
  j["sim_time"] = r.sim_time;
  j["cpu_time"] = r.cpu_time;
  std::ofstream out(path);
  MCID_THROW_UNLESS(out.good(), InputError, path, ": cannot create the file");
  out << j.dump(2) << "\n";
  MCID_THROW_UNLESS(out.good(), InputError, path, ": write failed");
}

RunRecord readRunRecord(const std::string& run_dir) {
  const std::string path = (std::filesystem::path(run_dir) / "run.json").string();
  std::ifstream in(path);
  MCID_THROW_UNLESS(in.good(), InputError, run_dir,
                    ": no run.json (is it the output directory of `mcid run`?)");
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(in);
    RunRecord r;
    r.scenario_file = j.at("scenario_file").get<std::string>();
    r.sets = j.value("sets", std::vector<std::string>{});
    r.pushes = j.value("pushes", std::vector<std::string>{});
    r.seed = j.value("seed", std::uint64_t{0});
    r.duration = j.value("duration", 0.0);
    r.log = j.value("log", std::string("log.h5"));
    r.log_hz = j.value("log_hz", 0.0);
    r.sim_time = j.value("sim_time", 0.0);
    r.cpu_time = j.value("cpu_time", 0.0);
    return r;
  } catch (const nlohmann::json::exception& e) {
    throw InputError(path + ": " + e.what());
  }
}

}  // namespace mcid
