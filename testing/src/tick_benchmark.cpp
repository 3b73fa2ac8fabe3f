#include "mcid/testing/tick_benchmark.hpp"

#include <algorithm>
#include <chrono>
#include <ctime>

#include <Eigen/Cholesky>
#include <Eigen/Geometry>

#include "mcid/core/errors.hpp"
#include "mcid/model/frames.hpp"
#include "mcid/model/kinematics.hpp"
#include "mcid/optimization/dense_qp.hpp"
#include "mcid/planning/centroidal_reference.hpp"
#include "mcid/planning/com_trajectory_optimizer.hpp"
#include "mcid/planning/hold_plan.hpp"
#include "mcid/planning/stance_posture.hpp"
#include "mcid/testing/qp_benchmark.hpp"

namespace mcid {

namespace {
double threadCpuUs() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) * 1e6 + static_cast<double>(ts.tv_nsec) * 1e-3;
}

// Every solve runs to its end: the preset's per-solve budget (issue 10.3) is a run-time guard,
// proven by test_qp_budget_closed_loop. Left on, one tick that a loaded machine (or a sanitizer
// build) slows past it would become a safe-command tick, and change what is timed or tested.
ControllerParams unbudgeted(const ControllerParams& params) {
  ControllerParams p = params;
  p.qp_time_limit_fraction = 0.0;
  p.qp.settings.time_limit_us = 0.0;
  return p;
}
}  // namespace

double TickBenchSetup::tick() {
  plant->measure(measurements);
  const double c0 = threadCpuUs();
  const auto t0 = std::chrono::steady_clock::now();
  controller->update(measurements, output);
  const auto t1 = std::chrono::steady_clock::now();
  last_cpu_us = threadCpuUs() - c0;
  plant->step(output.joint_torques, 1e-3);
  return std::chrono::duration<double, std::micro>(t1 - t0).count();
}

TickBenchSetup makeTickBenchSetup(const Model& model,
                                  const RobotConfig& robot,
                                  const ControllerParams& params,
                                  int contact_count,
                                  double duration,
                                  const FourContactStance* stance) {
  MCID_THROW_UNLESS(contact_count == 2 || contact_count == 4, InputError,
                    "tick benchmark: contact count must be 2 or 4, got ", contact_count);
  std::vector<std::string> surfaces{"left_sole", "right_sole"};
  Eigen::VectorXd q0 = defaultStandingConfiguration(model, robot);
  std::vector<Eigen::Vector3d> ratios;
  if (contact_count == 4 && stance != nullptr) {
    MCID_CHECK_SIZE("tick benchmark: the 4-contact stance's q", stance->q.size(), model.nq());
    surfaces.insert(surfaces.end(), {"left_palm", "right_palm"});
    q0 = stance->q;
    ratios = stance->ratios.empty() ? std::vector<Eigen::Vector3d>{{0.5, 0.5, 0.4},
                                                                   {0.5, 0.5, 0.4},
                                                                   {0.0, 0.0, 0.1},
                                                                   {0.0, 0.0, 0.1}}
                                    : stance->ratios;
  } else if (contact_count == 4) {
    // Section 5.2's stance: palms on plates slanted at 45° in front of the robot, the hands
    // taking 10 % of the weight each (the plan's initial hand placement ratios).
    surfaces.insert(surfaces.end(), {"left_palm", "right_palm"});
    Data data(model);
    forwardKinematics(model, data, q0);
    std::vector<PostureTarget> targets;
    for (const char* sole : {"left_sole", "right_sole"}) {
      const FrameIndex f = model.frameIndex(robot.surfaces[robot.surfaceIndex(sole)].frame);
      targets.push_back({f, framePose(model, data, f)});
    }
    const Eigen::Matrix3d plate =
        Eigen::AngleAxisd(-M_PI / 4, Eigen::Vector3d::UnitY()).toRotationMatrix();
    for (const auto& [palm, y] : {std::pair{"left_palm", 0.25}, std::pair{"right_palm", -0.25}}) {
      const FrameIndex f = model.frameIndex(robot.surfaces[robot.surfaceIndex(palm)].frame);
      targets.push_back({f, Transform{plate, Eigen::Vector3d(0.45, y, 1.25)}});
    }
    const StancePostureResult posture = solveStancePosture(model, q0, targets);
    MCID_THROW_UNLESS(posture.converged, InputError,
                      "tick benchmark: the 4-contact stance is out of "
                      "reach (pose error ",
                      posture.max_error, ")");
    q0 = posture.q;
    ratios = {{0.5, 0.5, 0.4}, {0.5, 0.5, 0.4}, {0.0, 0.0, 0.1}, {0.0, 0.0, 0.1}};
  }
  ContactPlan plan = holdPlan(model, robot, q0, surfaces, duration, ratios);
  CentroidalReference centroidal = optimizeComTrajectory(plan);
  TickBenchSetup s;
  s.contacts = contact_count;
  s.controller = std::make_unique<WholeBodyController>(model, robot, std::move(plan),
                                                       std::move(centroidal), unbudgeted(params));
  s.plant = std::make_unique<RigidContactPlant>(model, robot, q0, surfaces);
  s.measurements =
      RobotMeasurements(model.jointCount(), static_cast<int>(robot.force_sensors.size()));
  s.output = ControllerOutput(model.jointCount());
  s.plant->measure(s.measurements);
  s.controller->start(s.measurements);
  return s;
}

TickBenchRow runTickBenchmark(const Model& model,
                              const RobotConfig& robot,
                              const ControllerParams& params,
                              int contact_count,
                              int ticks,
                              const FourContactStance* stance) {
  MCID_THROW_UNLESS(ticks > 0, InputError, "tick benchmark: ticks must be > 0, got ", ticks);
  TickBenchSetup s =
      makeTickBenchSetup(model, robot, params, contact_count, ticks * 1e-3 + 2.0, stance);
  for (int i = 0; i < 200; ++i) s.tick();  // warm-up: caches, warm start
  std::vector<double> total, cpu, est, model_us, tasks, qp, torque, floor_us, solve_us;
  for (auto* v : {&total, &cpu, &est, &model_us, &tasks, &qp, &torque, &floor_us, &solve_us})
    v->reserve(static_cast<std::size_t>(ticks));
  TickBenchRow row;
  row.contacts = contact_count;
  // The dense floor's matrix, sized once: the LLT below runs in place on a copy of H.
  Eigen::MatrixXd L = s.controller->lastQp().H;
  for (int i = 0; i < ticks; ++i) {
    total.push_back(s.tick());
    {
      const auto f0 = std::chrono::steady_clock::now();
      L = s.controller->lastQp().H;
      Eigen::internal::llt_inplace<double, Eigen::Lower>::blocked(L);
      const auto f1 = std::chrono::steady_clock::now();
      floor_us.push_back(std::chrono::duration<double, std::micro>(f1 - f0).count());
    }
    cpu.push_back(s.last_cpu_us);
    const TickTiming& t = s.controller->lastTiming();
    est.push_back(t.estimation);
    model_us.push_back(t.model);
    tasks.push_back(t.tasks);
    qp.push_back(t.qp);
    solve_us.push_back(s.controller->lastQpResult().solve_us);
    torque.push_back(t.torque);
    if (const TickStatus& st = s.controller->lastStatus(); !st.ok()) {
      if (row.safety_events++ == 0) row.first_safety_reason = safetyReasonName(st.safety);
    }
  }
  row.variables = s.controller->qpVariables();
  row.ticks = ticks;
  row.median_us = percentile(total, 0.5);
  row.p99_us = percentile(total, 0.99);
  row.cpu_median_us = percentile(cpu, 0.5);
  row.cpu_p99_us = percentile(cpu, 0.99);
  row.estimation_us = percentile(est, 0.5);
  row.model_us = percentile(model_us, 0.5);
  row.tasks_us = percentile(tasks, 0.5);
  row.qp_us = percentile(qp, 0.5);
  row.torque_us = percentile(torque, 0.5);
  row.qp_solve_us = percentile(solve_us, 0.5);
  row.floor_median_us = percentile(floor_us, 0.5);
  row.floor_p99_us = percentile(floor_us, 0.99);
  return row;
}

}  // namespace mcid
