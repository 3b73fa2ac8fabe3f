// mcid.run (a closed-loop scenario in Bullet, as `mcid run` runs it, the log kept in memory),
// mcid.read_log (a log.h5 / log.csv on disk) and mcid.bench_tick (`mcid bench tick`).
#include <optional>
#include <string>
#include <vector>

#include "bindings.hpp"
#include <pybind11/eigen.h>
#include <pybind11/stl.h>

#include "mcid/bullet_sim/log_file.hpp"
#include "mcid/config/controller_params_loader.hpp"
#include "mcid/config/paths.hpp"
#include "mcid/config/robot_config_loader.hpp"
#include "mcid/core/errors.hpp"
#include "mcid/model/robot_model.hpp"
#include "mcid/model/urdf_parser.hpp"
#include "mcid/runner/scenario_run.hpp"
#include "mcid/testing/tick_benchmark.hpp"

namespace py = pybind11;

namespace mcid::python {

namespace {

/// The signals of a log as the columns of one (rows × signals) matrix: numpy slices it per
/// signal without copying (mcid/__init__.py).
py::tuple logTuple(std::vector<std::string> names, Eigen::MatrixXd values) {
  return py::make_tuple(std::move(names), std::move(values));
}

/// summary.json's text, the signal names, the logged rows (every `log_stride`-th tick).
py::tuple run(const std::string& scenario,
              const std::vector<std::string>& sets,
              const std::vector<std::string>& pushes,
              std::optional<double> duration,
              std::optional<long> seed,
              int log_stride) {
  MCID_THROW_UNLESS(log_stride >= 1, InputError, "log_stride: expected an integer >= 1, got ",
                    log_stride);
  MCID_THROW_UNLESS(!seed || *seed >= 0, InputError, "seed: expected an integer >= 0");
  RunRequest request;
  request.scenario_file = scenario;
  request.sets = sets;
  request.pushes = pushes;
  request.duration = duration;
  if (seed) request.seed = static_cast<std::uint64_t>(*seed);
  std::string summary_json;
  std::vector<std::string> names;
  Eigen::MatrixXd values;
  {
    py::gil_scoped_release release;  // minutes of simulation: let other Python threads run
    ScenarioRun scenario_run(request);
    ClosedLoop& loop = scenario_run.loop();
    names = loop.registry().names();
    const Eigen::Index columns = static_cast<Eigen::Index>(names.size());
    std::vector<double> rows;  // row-major, as the buffers hold them
    long pushed = 0;
    const RunSummary summary = loop.run({}, [&](const LogBuffer& buffer) {
      for (int i = 0; i < buffer.rows(); ++i, ++pushed)
        if (pushed % log_stride == 0)
          rows.insert(rows.end(), buffer.row(i), buffer.row(i) + buffer.columns());
    });
    const Eigen::Index row_count =
        columns > 0 ? static_cast<Eigen::Index>(rows.size()) / columns : 0;
    values =
        Eigen::Map<const Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>>(
            rows.data(), row_count, columns);
    summary_json = runSummaryJson(scenario_run.scenario().name, summary);
  }
  return py::make_tuple(summary_json, logTuple(std::move(names), std::move(values)));
}

py::tuple readLogFile(const std::string& path) {
  LogTable table = readLog(path);
  py::dict attributes;
  for (const auto& [name, value] : table.attributes) attributes[py::str(name)] = value;
  for (const auto& [name, value] : table.numeric_attributes) attributes[py::str(name)] = value;
  return py::make_tuple(logTuple(std::move(table.names), std::move(table.values)), attributes);
}

py::list benchTick(long ticks, const std::optional<std::string>& robot_file) {
  MCID_THROW_UNLESS(ticks > 0, InputError, "ticks must be > 0");
  const RobotConfig robot =
      config::loadRobotConfig(robot_file.value_or(config::defaultRobotConfigPath()));
  const Model model = buildRobotModel(robot);
  py::list rows;
  for (int contacts : {2, 4}) {
    const ControllerParams params = config::loadControllerParams(
        config::controllerPresetPath(contacts == 2 ? "bipedal" : "multi_contact"));
    TickBenchRow r;
    {
      py::gil_scoped_release release;
      r = runTickBenchmark(model, robot, params, contacts, static_cast<int>(ticks));
    }
    py::dict stages(py::arg("estimation") = r.estimation_us, py::arg("model") = r.model_us,
                    py::arg("tasks") = r.tasks_us, py::arg("qp") = r.qp_us,
                    py::arg("torque") = r.torque_us);
    rows.append(py::dict(
        py::arg("contacts") = r.contacts, py::arg("variables") = r.variables,
        py::arg("median_us") = r.median_us, py::arg("p99_us") = r.p99_us,
        py::arg("cpu_median_us") = r.cpu_median_us, py::arg("cpu_p99_us") = r.cpu_p99_us,
        py::arg("ticks") = r.ticks, py::arg("safety_events") = r.safety_events,
        py::arg("first_safety_reason") = r.first_safety_reason, py::arg("stages") = stages));
  }
  return rows;
}

}  // namespace

void bindRuns(py::module_& m) {
  m.def("_run", &run, py::arg("scenario"), py::arg("sets"), py::arg("pushes"), py::arg("duration"),
        py::arg("seed"), py::arg("log_stride"));
  m.def("_read_log", &readLogFile, py::arg("path"));
  m.def("bench_tick", &benchTick, py::arg("ticks") = 3000, py::arg("robot") = py::none(),
        R"doc(Times the whole control tick of the whole-body controller standing in closed loop
with the rigid-contact plant, with 2 contacts (soles, bipedal preset) and 4 (soles and palms,
multi-contact preset), as `mcid bench tick --json`: a list of dicts with contacts, variables,
median_us, p99_us, cpu_median_us, cpu_p99_us, ticks, safety_events, first_safety_reason,
stages {...}. The solves run to their end (the preset's per-solve budget is off).)doc");
}

}  // namespace mcid::python
