#include "mcid/planning/hold_plan.hpp"

#include "mcid/core/errors.hpp"
#include "mcid/model/all_terms.hpp"
#include "mcid/model/configuration.hpp"
#include "mcid/model/frames.hpp"

namespace mcid {

Eigen::VectorXd defaultStandingConfiguration(const Model& model, const RobotConfig& robot) {
  Eigen::VectorXd q = neutralConfiguration(model);
  q[2] = robot.default_base_height;
  for (const auto& [joint, angle] : robot.default_posture) q[7 + model.jointIndex(joint)] = angle;
  return q;
}

ContactPlan holdPlan(const Model& model,
                     const RobotConfig& robot,
                     const Eigen::VectorXd& q,
                     const std::vector<std::string>& surfaces,
                     double duration,
                     const std::vector<Eigen::Vector3d>& ratios) {
  MCID_THROW_UNLESS(!surfaces.empty(), InputError, "hold plan: no surfaces");
  MCID_THROW_UNLESS(ratios.empty() || ratios.size() == surfaces.size(), InputError,
                    "hold plan: expected ", surfaces.size(), " ratios, got ", ratios.size());
  Data data(model);
  computeAllTerms(model, data, q, Eigen::VectorXd::Zero(model.nv()));
  ContactPlan plan;
  plan.name = "hold";
  plan.gravity = -model.gravity().z();
  ContactPhase phase;
  phase.duration = duration;
  phase.com_height = data.com_position.z();
  for (std::size_t i = 0; i < surfaces.size(); ++i) {
    const int s = robot.surfaceIndex(surfaces[i]);
    MCID_THROW_UNLESS(s >= 0, InputError, "hold plan: unknown surface '", surfaces[i],
                      "' of robot '", robot.name, "'");
    const ContactSurfaceConfig& sc = robot.surfaces[s];
    plan.contacts.push_back({sc.name, sc.vertices, sc.friction, {}});
    const Transform X = framePose(model, data, model.frameIndex(sc.frame));
    PhaseContact pc;
    pc.contact = static_cast<int>(i);
    pc.p_WS = X.translation;
    pc.R_WS = X.rotation;
    pc.ratio = ratios.empty()
                   ? Eigen::Vector3d::Constant(1.0 / static_cast<double>(surfaces.size()))
                   : ratios[i];
    phase.contacts.push_back(pc);
  }
  plan.phases.push_back(phase);
  validatePlan(plan);
  return plan;
}

}  // namespace mcid
