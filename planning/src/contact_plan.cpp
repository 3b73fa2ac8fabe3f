#include "mcid/planning/contact_plan.hpp"

#include <cmath>
#include <sstream>

#include "mcid/core/errors.hpp"

namespace mcid {

namespace {
// Minimum pendulum height z_G − Σ σ p_z (eq. 12 needs h_G > 0 for a LIP).
constexpr double kMinPendulumHeight = 0.1;
constexpr double kRatioSumTolerance = 1e-6;

std::string str(const Eigen::Vector3d& v) {
  std::ostringstream os;
  os << "(" << v.x() << ", " << v.y() << ", " << v.z() << ")";
  return os.str();
}

std::string where(const ContactPlan& plan, int k, int j) {
  std::string s = "plan '" + plan.name + "': phases[" + std::to_string(k) + "]";
  if (j >= 0) {
    const int c = plan.phases[k].contacts[j].contact;
    s += ".contacts[" + std::to_string(j) + "]";
    if (c >= 0 && c < static_cast<int>(plan.contacts.size()))
      s += " (" + plan.contacts[c].name + ")";
  }
  return s;
}

// Value at the start of phase k of a per-contact quantity `field` that is given at phase ends:
// the previous phase's end value if the contact was active there, else `fresh`.
template <class Field, class T>
T startValue(const ContactPlan& plan, int k, int j, Field field, const T& fresh) {
  const PhaseContact& pc = plan.phases[k].contacts[j];
  if (k == 0) return field(pc);
  const int prev = plan.phases[k - 1].find(pc.contact);
  return prev < 0 ? fresh : field(plan.phases[k - 1].contacts[prev]);
}
}  // namespace

int ContactPhase::find(int contact) const {
  for (std::size_t j = 0; j < contacts.size(); ++j)
    if (contacts[j].contact == contact) return static_cast<int>(j);
  return -1;
}

double ContactPlan::duration() const { return phaseStart(static_cast<int>(phases.size())); }

double ContactPlan::phaseStart(int k) const {
  double t = 0.0;
  for (int i = 0; i < k; ++i) t += phases[i].duration;
  return t;
}

int ContactPlan::phaseAt(double t) const {
  double end = 0.0;
  for (std::size_t k = 0; k < phases.size(); ++k) {
    end += phases[k].duration;
    if (t < end) return static_cast<int>(k);
  }
  return static_cast<int>(phases.size()) - 1;
}

int ContactPlan::contactIndex(const std::string& contact_name) const {
  for (std::size_t i = 0; i < contacts.size(); ++i)
    if (contacts[i].name == contact_name) return static_cast<int>(i);
  return -1;
}

ContactSurface ContactPlan::surface(int phase, int index_in_phase) const {
  const PhaseContact& pc = phases[phase].contacts[index_in_phase];
  const PlanContact& c = contacts[pc.contact];
  return ContactSurface{c.name, pc.p_WS, pc.R_WS, c.vertices, c.friction};
}

void validatePlan(const ContactPlan& plan) {
  const std::string name = "plan '" + plan.name + "'";
  MCID_THROW_UNLESS(std::isfinite(plan.gravity) && plan.gravity > 0.0, InputError, name,
                    ": gravity must be > 0, got ", plan.gravity);
  MCID_THROW_UNLESS(!plan.contacts.empty(), InputError, name, ": expected at least one contact");
  MCID_THROW_UNLESS(!plan.phases.empty(), InputError, name, ": expected at least one phase");
  for (std::size_t i = 0; i < plan.contacts.size(); ++i) {
    const PlanContact& c = plan.contacts[i];
    ContactSurface s;
    s.vertices = c.vertices;
    s.friction = c.friction;
    validateContactSurface(s, name + ": contacts[" + std::to_string(i) + "] (" + c.name + ")");
    MCID_THROW_UNLESS(std::isfinite(c.swing.apex_height) && std::isfinite(c.swing.toe_lift_angle) &&
                          std::isfinite(c.swing.heel_strike_angle),
                      InputError, name, ": contacts[", i, "] (", c.name,
                      "): swing parameters must be finite");
    for (std::size_t k = 0; k < i; ++k)
      MCID_THROW_UNLESS(plan.contacts[k].name != c.name, InputError, name,
                        ": duplicate contact name '", c.name, "'");
  }
  const int n_contacts = static_cast<int>(plan.contacts.size());
  // Structure first (indices, durations), so that later checks may look at neighbouring phases.
  for (int k = 0; k < static_cast<int>(plan.phases.size()); ++k) {
    const ContactPhase& ph = plan.phases[k];
    MCID_THROW_UNLESS(std::isfinite(ph.duration) && ph.duration > 0.0, InputError,
                      where(plan, k, -1), ": duration must be > 0, got ", ph.duration);
    MCID_THROW_UNLESS(std::isfinite(ph.com_height), InputError, where(plan, k, -1),
                      ": com_height must be finite");
    MCID_THROW_UNLESS(!ph.contacts.empty(), InputError, where(plan, k, -1),
                      ": expected at least one active contact");
    for (int j = 0; j < static_cast<int>(ph.contacts.size()); ++j) {
      const PhaseContact& pc = ph.contacts[j];
      MCID_THROW_UNLESS(pc.contact >= 0 && pc.contact < n_contacts, InputError, where(plan, k, j),
                        ": contact index must be in 0..", n_contacts - 1, ", got ", pc.contact);
      MCID_THROW_UNLESS(ph.find(pc.contact) == j, InputError, where(plan, k, j),
                        ": contact listed twice");
    }
  }
  for (int k = 0; k < static_cast<int>(plan.phases.size()); ++k) {
    const ContactPhase& ph = plan.phases[k];
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    Eigen::Vector2d virtual_height = Eigen::Vector2d::Zero();
    for (int j = 0; j < static_cast<int>(ph.contacts.size()); ++j) {
      const PhaseContact& pc = ph.contacts[j];
      const std::string at = where(plan, k, j);
      ContactSurface s = plan.surface(k, j);
      validateContactSurface(s, at);
      MCID_THROW_UNLESS(pc.local_cop.allFinite() && pc.ratio.allFinite(), InputError, at,
                        ": local_cop and ratio must be finite");
      MCID_THROW_UNLESS((pc.ratio.array() >= 0.0).all() && (pc.ratio.array() <= 1.0).all(),
                        InputError, at, ": ratio components must be in [0, 1], got ",
                        str(pc.ratio));
      sum += pc.ratio;
      virtual_height += pc.ratio.head<2>() * pc.copInWorld().z();
      if (k + 1 < static_cast<int>(plan.phases.size())) {
        const int next = plan.phases[k + 1].find(pc.contact);
        if (next < 0) {
          MCID_THROW_UNLESS(pc.ratio.isZero(0.0), InputError, at,
                            ": the contact is released in phases[", k + 1,
                            "], so its ratio must end at (0, 0, 0), got ", str(pc.ratio));
        } else {
          const PhaseContact& pn = plan.phases[k + 1].contacts[next];
          MCID_THROW_UNLESS(
              (pn.p_WS - pc.p_WS).norm() < 1e-9 && (pn.R_WS - pc.R_WS).cwiseAbs().maxCoeff() < 1e-9,
              InputError, where(plan, k + 1, next),
              ": an active contact cannot move: its placement differs from phases[", k, "]");
        }
      }
    }
    MCID_THROW_UNLESS((sum.array() - 1.0).abs().maxCoeff() <= kRatioSumTolerance, InputError,
                      where(plan, k, -1), ": ratios must sum to 1 on each axis, got ", str(sum));
    const double h = ph.com_height - virtual_height.maxCoeff();
    MCID_THROW_UNLESS(h >= kMinPendulumHeight, InputError, where(plan, k, -1),
                      ": com_height must exceed the virtual height by at least ",
                      kMinPendulumHeight, " m, got a pendulum height of ", h, " m");
  }
}

RatioSample ratioAt(const ContactPlan& plan, int k, int j, double t) {
  const ContactPhase& ph = plan.phases[k];
  const Eigen::Vector3d end = ph.contacts[j].ratio;
  const Eigen::Vector3d start = startValue(
      plan, k, j, [](const PhaseContact& c) { return c.ratio; }, Eigen::Vector3d::Zero().eval());
  const Profile s = profileInTime(smoothStep, t, plan.phaseStart(k), ph.duration);
  const Eigen::Vector3d delta = end - start;
  return {start + s.value * delta, s.first * delta, s.second * delta};
}

void ratiosAt(const ContactPlan& plan, double t, Eigen::Ref<Eigen::Matrix3Xd> ratios) {
  MCID_CHECK_SIZE("ratiosAt: columns", ratios.cols(), plan.contacts.size());
  ratios.setZero();
  const int k = plan.phaseAt(t);
  for (int j = 0; j < static_cast<int>(plan.phases[k].contacts.size()); ++j)
    ratios.col(plan.phases[k].contacts[j].contact) = ratioAt(plan, k, j, t).value;
}

Profile comHeightAt(const ContactPlan& plan, double t) {
  const int k = plan.phaseAt(t);
  const double end = plan.phases[k].com_height;
  const double start = k == 0 ? end : plan.phases[k - 1].com_height;
  const Profile s = profileInTime(smoothStep, t, plan.phaseStart(k), plan.phases[k].duration);
  return {start + s.value * (end - start), s.first * (end - start), s.second * (end - start)};
}

ZmpSample desiredZmpAt(const ContactPlan& plan, double t) {
  const int k = plan.phaseAt(t);
  const ContactPhase& ph = plan.phases[k];
  const Profile s = profileInTime(smoothStep, t, plan.phaseStart(k), ph.duration);
  ZmpSample out;
  for (int j = 0; j < static_cast<int>(ph.contacts.size()); ++j) {
    const PhaseContact& pc = ph.contacts[j];
    const Eigen::Vector3d sigma = ratioAt(plan, k, j, t).value;
    // The desired local CoP moves between phase ends like the ratios do.
    const Eigen::Vector2d cop_start = startValue(
        plan, k, j, [](const PhaseContact& c) { return c.local_cop; }, pc.local_cop);
    const Eigen::Vector2d cop = cop_start + s.value * (pc.local_cop - cop_start);
    const Eigen::Vector3d p = pc.p_WS + pc.R_WS.leftCols<2>() * cop;
    out.zmp += sigma.z() * p.head<2>();
    out.virtual_height += sigma.head<2>() * p.z();
  }
  return out;
}

}  // namespace mcid
