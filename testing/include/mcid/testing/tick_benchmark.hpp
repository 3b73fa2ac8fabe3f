#pragma once
// The cost of the whole control tick (estimation, model update, tasks and constraints, QP,
// torque law) on TALOS standing with 2 contacts (feet) or 4 (feet and hands), in closed loop with
// the rigid-contact plant so that the QP's warm start sees real tick-to-tick changes. Behind
// `mcid bench tick` and benchmarks/bench_tick.cpp.

#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "mcid/control/controller_params.hpp"
#include "mcid/control/whole_body_controller.hpp"
#include "mcid/model/robot_config.hpp"
#include "mcid/testing/rigid_contact_plant.hpp"

namespace mcid {

/// A controller and its plant, ready to tick. Keeps references to model and robot.
struct TickBenchSetup {
  std::unique_ptr<WholeBodyController> controller;
  std::unique_ptr<RigidContactPlant> plant;
  RobotMeasurements measurements;
  ControllerOutput output;
  int contacts = 0;

  /// measure → controller update → plant step; returns the update's wall time in µs and
  /// stores its thread CPU time (which excludes being descheduled) in `last_cpu_us`.
  double tick();
  double last_cpu_us = 0.0;
};

/// Where the 4-contact row stands: a whole-body configuration with the palms where their
/// plates are (e.g. a quadruple-support scenario's start) and the hold plan's ratios (empty:
/// section 5.2's 0.4 per sole and 0.1 per palm vertically).
struct FourContactStance {
  Eigen::VectorXd q;
  std::vector<Eigen::Vector3d> ratios;
};

/// The robot holding `contact_count` (2: soles, 4: soles and palms) surfaces where they are, for
/// `duration` s of plan: 2, at its default posture; 4, at `stance`, or without one at section
/// 5.2's stance sized for TALOS (palms on 45° plates 0.45 m ahead, 1.25 m up). The QP budget
/// is off (qp.time_limit_us and its fraction 0): every solve runs to its end. Allocates.
TickBenchSetup makeTickBenchSetup(const Model& model,
                                  const RobotConfig& robot,
                                  const ControllerParams& params,
                                  int contact_count,
                                  double duration,
                                  const FourContactStance* stance = nullptr);

struct TickBenchRow {
  int contacts = 0;
  int variables = 0;                             ///< QP size n = nv + generators
  double median_us = 0.0, p99_us = 0.0;          ///< wall time
  double cpu_median_us = 0.0, cpu_p99_us = 0.0;  ///< thread CPU time
  /// Per-stage medians (µs), as in TickTiming: estimation (checks, plan, floating base), model
  /// (update and contacts), tasks (integral term, tasks, constraints), QP, torque (law, logs).
  double estimation_us = 0.0, model_us = 0.0, tasks_us = 0.0, qp_us = 0.0, torque_us = 0.0;
  /// Median of the solver's own time within the QP stage (the rest of it forms H, g and rows).
  double qp_solve_us = 0.0;
  /// The dense floor, measured in the same run: one dense LLT of the tick's QP Hessian (n × n,
  /// copied and factorised by Eigen), timed after every tick on that tick's H. Median and p99.
  double floor_median_us = 0.0, floor_p99_us = 0.0;
  double floorRatio() const { return floor_median_us > 0.0 ? median_us / floor_median_us : 0.0; }
  int ticks = 0;
  int safety_events = 0;            ///< ticks that ended in the safe command
  std::string first_safety_reason;  ///< the first such tick's reason ("" when none)
};

/// Times `ticks` control ticks after a warm-up, per contact count.
TickBenchRow runTickBenchmark(const Model& model,
                              const RobotConfig& robot,
                              const ControllerParams& params,
                              int contact_count,
                              int ticks,
                              const FourContactStance* stance = nullptr);

}  // namespace mcid
