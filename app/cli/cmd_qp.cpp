// mcid qp: solve a dense QP given as JSON, or benchmark the QP solvers on controller-shaped QPs.
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <map>
#include <memory>
#include <sstream>
#include <tuple>

#include "commands.hpp"
#include <nlohmann/json.hpp>

#include "mcid/core/errors.hpp"
#include "mcid/optimization/dense_qp.hpp"
#include "mcid/optimization/qp_solver.hpp"
#include "mcid/testing/controller_qp_sequence.hpp"
#include "mcid/testing/qp_benchmark.hpp"

namespace mcid::cli {

const char* const kQpUsage =
    "usage: mcid qp solve FILE.json [--solver active-set|ipopt|auto]\n"
    "       mcid qp bench [--json] [--ticks N]\n"
    "       mcid qp generate [--tasks table2|random-sparse] [--contacts 2|4] [--seed N]\n"
    "\n"
    "solve: min 1/2 x'Hx + g'x + 1/2 |A_ls x - b_ls|^2\n"
    "       s.t.  A_eq x = b_eq,  lb_A <= A x <= ub_A,  lb <= x <= ub.\n"
    "  FILE.json: {\"H\": rows, \"g\": [...], \"A_eq\": rows, \"b_eq\": [...], \"A\": rows,\n"
    "              \"lb_A\": [...], \"ub_A\": [...], \"lb\": [...], \"ub\": [...],\n"
    "              \"A_ls\": rows, \"b_ls\": [...]}\n"
    "  A missing key means no such rows (or no bounds); a null entry means unbounded.\n"
    "  A_ls, b_ls: least-squares rows of the objective, kept factored (never multiplied out):\n"
    "  put rows with very large weights there (see docs/optimization.md).\n"
    "  Prints {\"status\", \"x\", \"objective\", \"iterations\", \"solve_us\", \"kkt\", "
    "\"backend\"}.\n"
    "  --solver   active-set (default: in-house, warm-startable), ipopt, or auto\n"
    "             (active-set, then Ipopt if it fails)\n"
    "  exit status: 0 solved, 1 not solved (e.g. infeasible), 2 bad input\n"
    "\n"
    "bench: times the solvers on a drifting sequence of controller-shaped QPs (n = 68: two feet,\n"
    "  n = 100: feet and hands), cold and warm, against one dense LLT of H (the floor).\n"
    "  --json     a list of {\"n\", \"solver\", \"mode\", \"median_us\", \"p99_us\"}\n"
    "  --ticks N  timed ticks per in-house row (default 400; Ipopt rows: at most 25)\n"
    "  Rows for both task sets: table2 (the controller's tasks) and random-sparse.\n"
    "\n"
    "generate: prints one controller-shaped QP as FILE.json (the benchmark's data):\n"
    "  --tasks     table2 (default) or random-sparse (issue 10.1's ill-conditioned class:\n"
    "              cond(H) 1e16-1e17, the 1e10 rows as A_ls)\n"
    "  --contacts  2 (n = 68, default) or 4 (n = 100)\n"
    "  --seed N    the generator's seed (default 1)\n";

namespace {

using nlohmann::json;

std::string readFile(const std::string& path) {
  std::ifstream in(path);
  MCID_THROW_UNLESS(in.good(), InputError, path, ": cannot open file");
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

double number(const json& v, const std::string& where, bool null_is, double null_value) {
  if (v.is_null()) {
    MCID_THROW_UNLESS(null_is, InputError, where, ": expected a number, got null");
    return null_value;
  }
  MCID_THROW_UNLESS(v.is_number(), InputError, where, ": expected a number, got ", v.type_name());
  const double d = v.get<double>();
  MCID_THROW_UNLESS(std::isfinite(d), InputError, where, ": expected a finite number");
  return d;
}

Eigen::VectorXd vectorAt(const json& doc,
                         const std::string& file,
                         const char* key,
                         bool nullable,
                         double null_value,
                         Eigen::Index default_size,
                         double default_value) {
  if (!doc.contains(key)) return Eigen::VectorXd::Constant(default_size, default_value);
  const json& v = doc[key];
  const std::string where = file + ": " + key;
  MCID_THROW_UNLESS(v.is_array(), InputError, where, ": expected a list of numbers, got ",
                    v.type_name());
  Eigen::VectorXd out(static_cast<Eigen::Index>(v.size()));
  for (std::size_t i = 0; i < v.size(); ++i)
    out[static_cast<Eigen::Index>(i)] =
        number(v[i], where + "[" + std::to_string(i) + "]", nullable, null_value);
  return out;
}

/// Rows of a matrix; a missing key gives 0 × cols.
Eigen::MatrixXd matrixAt(const json& doc,
                         const std::string& file,
                         const char* key,
                         Eigen::Index cols) {
  if (!doc.contains(key)) return Eigen::MatrixXd::Zero(0, cols);
  const json& v = doc[key];
  const std::string where = file + ": " + key;
  MCID_THROW_UNLESS(v.is_array(), InputError, where, ": expected a list of rows, got ",
                    v.type_name());
  Eigen::MatrixXd out(static_cast<Eigen::Index>(v.size()), cols);
  for (std::size_t i = 0; i < v.size(); ++i) {
    const std::string row = where + "[" + std::to_string(i) + "]";
    MCID_THROW_UNLESS(v[i].is_array(), InputError, row, ": expected a list of numbers, got ",
                      v[i].type_name());
    MCID_THROW_UNLESS(static_cast<Eigen::Index>(v[i].size()) == cols, InputError, row,
                      ": expected ", cols, " entries (one per variable), got ", v[i].size());
    for (std::size_t j = 0; j < v[i].size(); ++j)
      out(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j)) =
          number(v[i][j], row + "[" + std::to_string(j) + "]", false, 0.0);
  }
  return out;
}

DenseQp loadQp(const std::string& path) {
  json doc;
  try {
    doc = json::parse(readFile(path));
  } catch (const json::parse_error& e) {
    throw InputError(path + ": not valid JSON: " + e.what());
  }
  MCID_THROW_UNLESS(doc.is_object(), InputError, path, ": expected a JSON object, got ",
                    doc.type_name());
  static const char* const kKeys[] = {"H",    "g",  "A_eq", "b_eq", "A",   "lb_A",
                                      "ub_A", "lb", "ub",   "A_ls", "b_ls"};
  for (const auto& item : doc.items()) {
    bool known = false;
    for (const char* k : kKeys) known = known || item.key() == k;
    MCID_THROW_UNLESS(known, InputError, path, ": unknown key '", item.key(),
                      "', expected H, g, A_eq, b_eq, A, lb_A, ub_A, lb, ub, A_ls, b_ls");
  }
  MCID_THROW_UNLESS(doc.contains("H"), InputError, path, ": missing key 'H'");
  MCID_THROW_UNLESS(doc["H"].is_array() && !doc["H"].empty(), InputError, path,
                    ": H: expected a non-empty list of rows");
  const Eigen::Index n = static_cast<Eigen::Index>(doc["H"].size());
  DenseQp qp;
  qp.H = matrixAt(doc, path, "H", n);
  qp.g = vectorAt(doc, path, "g", false, 0.0, n, 0.0);
  qp.A_eq = matrixAt(doc, path, "A_eq", n);
  qp.b_eq = vectorAt(doc, path, "b_eq", false, 0.0, qp.A_eq.rows(), 0.0);
  qp.A = matrixAt(doc, path, "A", n);
  qp.lb_A = vectorAt(doc, path, "lb_A", true, -kQpInfinity, qp.A.rows(), -kQpInfinity);
  qp.ub_A = vectorAt(doc, path, "ub_A", true, kQpInfinity, qp.A.rows(), kQpInfinity);
  qp.lb = vectorAt(doc, path, "lb", true, -kQpInfinity, n, -kQpInfinity);
  qp.ub = vectorAt(doc, path, "ub", true, kQpInfinity, n, kQpInfinity);
  qp.A_ls = matrixAt(doc, path, "A_ls", n);
  qp.b_ls = vectorAt(doc, path, "b_ls", false, 0.0, qp.A_ls.rows(), 0.0);
  validateDenseQp(qp, path);
  return qp;
}

json toJson(const Eigen::VectorXd& v) {
  json a = json::array();
  for (Eigen::Index i = 0; i < v.size(); ++i) a.push_back(v[i]);
  return a;
}

struct QpLine {
  std::vector<std::string> positionals;  ///< solve FILE.json | bench | generate
  std::optional<std::string> solver;
  bool json = false;
  std::optional<long> ticks;
  std::optional<std::string> tasks;  ///< generate
  std::optional<long> contacts, seed;
};

void rejectGenerateOptions(const QpLine& line, const char* sub) {
  if (line.tasks || line.contacts || line.seed)
    throw UsageError(
        std::string("--tasks, --contacts and --seed belong to 'mcid qp generate', not '") + sub +
        "'");
}

json rowsToJson(const Eigen::MatrixXd& m) {
  json a = json::array();
  for (Eigen::Index i = 0; i < m.rows(); ++i) a.push_back(toJson(m.row(i).transpose()));
  return a;
}

/// Infinite bounds as null, as loadQp reads them.
json boundsToJson(const Eigen::VectorXd& v) {
  json a = json::array();
  for (Eigen::Index i = 0; i < v.size(); ++i)
    a.push_back(std::isfinite(v[i]) ? json(v[i]) : json(nullptr));
  return a;
}

int runGenerate(const QpLine& line) {
  if (line.positionals.size() > 1)
    throw UsageError("unexpected argument '" + line.positionals[1] + "'");
  if (line.solver || line.json || line.ticks)
    throw UsageError("--solver, --json and --ticks do not apply to 'mcid qp generate'");
  ControllerQpOptions options;
  const std::string tasks = line.tasks.value_or("table2");
  if (tasks == "random-sparse")
    options.tasks = ControllerQpTasks::kRandomSparse;
  else if (tasks != "table2")
    throw UsageError("--tasks: expected table2 or random-sparse, got '" + tasks + "'");
  options.contacts = static_cast<int>(line.contacts.value_or(2));
  if (options.contacts != 2 && options.contacts != 4)
    throw UsageError("--contacts: expected 2 or 4, got " + std::to_string(options.contacts));
  const long seed = line.seed.value_or(1);
  if (seed < 0 || seed > 0xffffffffL)
    throw UsageError("--seed: expected 0..4294967295, got " + std::to_string(seed));
  options.seed = static_cast<unsigned>(seed);
  const ControllerQpSequence seq(options);
  const DenseQp& qp = seq.qp();
  json out;
  out["H"] = rowsToJson(qp.H);
  out["g"] = toJson(qp.g);
  out["A_eq"] = rowsToJson(qp.A_eq);
  out["b_eq"] = toJson(qp.b_eq);
  out["A"] = rowsToJson(qp.A);
  out["lb_A"] = boundsToJson(qp.lb_A);
  out["ub_A"] = boundsToJson(qp.ub_A);
  out["lb"] = boundsToJson(qp.lb);
  out["ub"] = boundsToJson(qp.ub);
  if (qp.numLeastSquaresRows() > 0) {
    out["A_ls"] = rowsToJson(qp.A_ls);
    out["b_ls"] = toJson(qp.b_ls);
  }
  std::cout << out.dump() << "\n";  // every double in round-trip precision
  return 0;
}

int runSolve(const QpLine& line) {
  if (line.positionals.size() != 2)
    throw UsageError(line.positionals.size() < 2
                         ? "missing FILE.json"
                         : "unexpected argument '" + line.positionals[2] + "'");
  if (line.json || line.ticks) throw UsageError("--json and --ticks belong to 'mcid qp bench'");
  rejectGenerateOptions(line, "solve");
  const std::string solver_name = line.solver.value_or("active-set");
  if (solver_name != "active-set" && solver_name != "ipopt" && solver_name != "auto")
    throw UsageError("--solver: expected active-set, ipopt or auto, got '" + solver_name + "'");
  const DenseQp qp = loadQp(line.positionals[1]);
  auto solver = makeQpSolver(solver_name);
  solver->setup(QpStructure::of(qp), QpSettings{});
  const QpResult& r = solver->solve(qp, WarmStart::kNone);
  json out;
  out["status"] = std::string(toString(r.status));
  out["x"] = toJson(r.x);
  out["objective"] = r.objective;
  out["iterations"] = r.iterations;
  out["solve_us"] = r.solve_us;
  out["kkt"] = {
      {"primal", r.kkt.primal}, {"dual", r.kkt.dual}, {"complementarity", r.kkt.complementarity}};
  out["backend"] = std::string(toString(r.backend));
  if (!r.solved()) out["message"] = std::string(r.messageView());
  std::cout << out.dump(2) << "\n";
  return r.solved() ? 0 : 1;
}

int runBenchmark(const QpLine& line) {
  if (line.positionals.size() > 1)
    throw UsageError("unexpected argument '" + line.positionals[1] + "'");
  if (line.solver) throw UsageError("--solver belongs to 'mcid qp solve'");
  rejectGenerateOptions(line, "bench");
  QpBenchOptions options;
  if (const auto& t = line.ticks) {
    if (*t < 1 || *t > 100000) throw UsageError("--ticks: expected 1..100000");
    options.ticks = static_cast<int>(*t);
  }
  const auto rows = runQpBenchmark(options);
  if (line.json) {
    json out = json::array();
    for (const auto& r : rows)
      out.push_back({{"n", r.n},
                     {"tasks", r.tasks},
                     {"solver", r.solver},
                     {"mode", r.mode},
                     {"median_us", r.median_us},
                     {"p99_us", r.p99_us}});
    std::cout << out.dump(2) << "\n";
    return 0;
  }
  // Ratios: Ipopt's median over this row's (same tasks, n and mode), this row over the dense
  // floor (same tasks and n).
  using Key = std::tuple<std::string, Eigen::Index, std::string>;
  std::map<Key, double> ipopt, floor_us;
  for (const auto& r : rows) {
    if (r.solver == "ipopt") ipopt[{r.tasks, r.n, r.mode}] = r.median_us;
    if (r.solver == "dense-floor") floor_us[{r.tasks, r.n, ""}] = r.median_us;
  }
  std::printf("QP solve time per tick, controller-shaped QPs drifting 1 %%/tick\n");
  std::printf("%-13s %5s  %-12s %-5s %11s %11s %9s %11s %6s\n", "tasks", "n", "solver", "mode",
              "median_us", "p99_us", "p99/med", "ipopt/this", "/floor");
  for (const auto& r : rows) {
    const Key key{r.tasks, r.n, r.mode};
    const double ip = ipopt.count(key) ? ipopt[key] : 0.0;
    const double fl = floor_us[{r.tasks, r.n, ""}];
    char ratio[32] = "-";
    if (r.solver != "dense-floor" && r.median_us > 0 && ip > 0)
      std::snprintf(ratio, sizeof ratio, "%.0f", ip / r.median_us);
    const std::string note =
        r.failures > 0 ? "  (" + std::to_string(r.failures) + " not solved)" : "";
    std::printf("%-13s %5ld  %-12s %-5s %11.1f %11.1f %9.2f %11s %6.1f%s\n", r.tasks.c_str(),
                static_cast<long>(r.n), r.solver.c_str(), r.mode.c_str(), r.median_us, r.p99_us,
                r.median_us > 0 ? r.p99_us / r.median_us : 0.0, ratio,
                fl > 0 ? r.median_us / fl : 0.0, note.c_str());
  }
  return 0;
}

}  // namespace

Job declareQp(CLI::App& app) {
  auto line = std::make_shared<QpLine>();
  addPositionals(app, line->positionals);
  addText(app, "solver", line->solver);
  addFlag(app, "json", line->json);
  addInteger(app, "ticks", line->ticks);
  addText(app, "tasks", line->tasks);
  addInteger(app, "contacts", line->contacts);
  addInteger(app, "seed", line->seed);
  return [line] {
    if (line->positionals.empty()) throw UsageError("missing subcommand: solve, bench or generate");
    const std::string& sub = line->positionals[0];
    if (sub == "solve") return runSolve(*line);
    if (sub == "bench") return runBenchmark(*line);
    if (sub == "generate") return runGenerate(*line);
    throw UsageError("unknown subcommand '" + sub + "', expected solve, bench or generate");
  };
}

}  // namespace mcid::cli
