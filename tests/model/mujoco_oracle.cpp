#include "mujoco_oracle.hpp"

#include <fstream>
#include <regex>
#include <sstream>
#include <stdexcept>

#include "cli_runner.hpp"

namespace mcid::test {

namespace {
using RowMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

std::string mujocoUrdf(const std::string& path, const Model& model) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  // Geometry plays no part in M, h, g, J or the CoM (inertiafromgeom is off), and MuJoCo 2.2.2
  // reads no COLLADA: drop every <visual> and <collision> element.
  const std::string text_with_geometry = ss.str();
  std::string text = std::regex_replace(text_with_geometry,
                                        std::regex("<(visual|collision)\\b[\\s\\S]*?</\\1>"), "");
  const auto robot = text.find("<robot");
  const auto open_end = text.find('>', robot);
  if (robot == std::string::npos || open_end == std::string::npos)
    throw std::runtime_error(path + ": no <robot> element");
  std::string extra =
      "<mujoco><compiler discardvisual=\"true\" fusestatic=\"false\" balanceinertia=\"false\" "
      "inertiafromgeom=\"false\" angle=\"radian\"/></mujoco>";
  if (model.hasFloatingBase())
    extra +=
        "<link name=\"world\"/><joint name=\"mcid_oracle_free\" type=\"floating\">"
        "<parent link=\"world\"/><child link=\"" +
        model.body(0).name + "\"/></joint>";
  text.insert(open_end + 1, extra);
  return text;
}
}  // namespace

MujocoOracle::MujocoOracle(const std::string& urdf_path, const Model& model) : model_(model) {
  static int counter = 0;
  const std::string file = writeTempFile("mujoco_oracle_" + std::to_string(counter++) + ".urdf",
                                         mujocoUrdf(urdf_path, model));
  char error[1000] = "";
  m_ = mj_loadXML(file.c_str(), nullptr, error, sizeof(error));
  if (m_ == nullptr) throw std::runtime_error("MuJoCo cannot load " + urdf_path + ": " + error);
  if (m_->nv != model.nv() || m_->nq != model.nq())
    throw std::runtime_error("MuJoCo model of " + urdf_path + " has other dimensions");
  m_->opt.disableflags |= mjDSBL_CONSTRAINT | mjDSBL_PASSIVE | mjDSBL_CONTACT;
  for (int k = 0; k < 3; ++k) m_->opt.gravity[k] = model.gravity()[k];
  d_ = mj_makeData(m_);
  root_body_ = body(model.body(0).name);
  for (JointIndex j = 0; j < model.jointCount(); ++j) {
    const int id = mj_name2id(m_, mjOBJ_JOINT, model.joint(j).name.c_str());
    if (id < 0) throw std::runtime_error("MuJoCo has no joint " + model.joint(j).name);
    qpos_adr_.push_back(m_->jnt_qposadr[id]);
    dof_adr_.push_back(m_->jnt_dofadr[id]);
    m_->dof_armature[m_->jnt_dofadr[id]] = model.joint(j).armature;
  }
  S_ = Eigen::MatrixXd::Zero(model.nv(), model.nv());
}

MujocoOracle::~MujocoOracle() {
  if (d_) mj_deleteData(d_);
  if (m_) mj_deleteModel(m_);
}

int MujocoOracle::body(const std::string& link) const {
  const int id = mj_name2id(m_, mjOBJ_BODY, link.c_str());
  if (id < 0) throw std::runtime_error("MuJoCo has no body " + link);
  return id;
}

void MujocoOracle::setState(const Eigen::VectorXd& q, const Eigen::VectorXd& v) {
  q_ = q;
  v_ = v;
  S_.setZero();
  int q0 = 0, v0 = 0;
  if (model_.hasFloatingBase()) {
    const Eigen::Vector4d quat = q.segment<4>(3).normalized();  // x y z w
    for (int k = 0; k < 3; ++k) d_->qpos[k] = q[k];
    d_->qpos[3] = quat[3];
    d_->qpos[4] = quat[0];
    d_->qpos[5] = quat[1];
    d_->qpos[6] = quat[2];
    const Eigen::Matrix3d R =
        Eigen::Quaterniond(quat[3], quat[0], quat[1], quat[2]).toRotationMatrix();
    S_.topLeftCorner<3, 3>().setIdentity();
    S_.block<3, 3>(3, 3) = R.transpose();
    q0 = 7;
    v0 = 6;
  }
  for (JointIndex j = 0; j < model_.jointCount(); ++j) {
    d_->qpos[qpos_adr_[j]] = q[q0 + j];
    S_(dof_adr_[j], v0 + j) = 1.0;
  }
  const Eigen::VectorXd nu = S_ * v;
  for (int k = 0; k < m_->nv; ++k) d_->qvel[k] = nu[k];
  mj_forward(m_, d_);
}

double MujocoOracle::totalMass() const {
  double mass = 0.0;
  for (int b = 0; b < m_->nbody; ++b) mass += m_->body_mass[b];
  return mass;
}

Eigen::MatrixXd MujocoOracle::massMatrix() const {
  RowMatrix M(m_->nv, m_->nv);
  mj_fullM(m_, M.data(), d_->qM);
  return S_.transpose() * M * S_;
}

Eigen::VectorXd MujocoOracle::bias() const {
  return S_.transpose() * Eigen::Map<const Eigen::VectorXd>(d_->qfrc_bias, m_->nv);
}

Eigen::VectorXd MujocoOracle::gravity() {
  const Eigen::VectorXd v = v_;
  setState(q_, Eigen::VectorXd::Zero(v.size()));
  const Eigen::VectorXd g = bias();
  setState(q_, v);
  return g;
}

Transform MujocoOracle::linkPose(const std::string& link) const {
  const int b = body(link);
  Transform X;
  X.translation = Eigen::Map<const Eigen::Vector3d>(d_->xpos + 3 * b);
  X.rotation = Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(d_->xmat + 9 * b);
  return X;
}

Eigen::MatrixXd MujocoOracle::linkJacobian(const std::string& link) const {
  RowMatrix jp(3, m_->nv), jr(3, m_->nv);
  mj_jacBody(m_, d_, jp.data(), jr.data(), body(link));
  Eigen::MatrixXd J(6, m_->nv);
  J << jp, jr;
  return J * S_;
}

Eigen::Vector3d MujocoOracle::com() const {
  return Eigen::Map<const Eigen::Vector3d>(d_->subtree_com + 3 * root_body_);
}

Eigen::MatrixXd MujocoOracle::comJacobian() {
  RowMatrix jp(3, m_->nv);
  mj_jacSubtreeCom(m_, d_, jp.data(), root_body_);
  return Eigen::MatrixXd(jp) * S_;
}

Eigen::VectorXd MujocoOracle::inverseDynamics(const Eigen::VectorXd& alpha_dot) {
  const Eigen::VectorXd nu_dot = S_ * alpha_dot;
  for (int k = 0; k < m_->nv; ++k) d_->qacc[k] = nu_dot[k];
  mj_inverse(m_, d_);
  return S_.transpose() * Eigen::Map<const Eigen::VectorXd>(d_->qfrc_inverse, m_->nv);
}

Eigen::VectorXd MujocoOracle::forwardDynamics(const Eigen::VectorXd& tau) {
  // S is orthogonal: the force whose power on ν equals τᵀ α is S τ.
  const Eigen::VectorXd f = S_ * tau;
  for (int k = 0; k < m_->nv; ++k) d_->qfrc_applied[k] = f[k];
  mj_forward(m_, d_);
  const Eigen::VectorXd a = S_.transpose() * Eigen::Map<const Eigen::VectorXd>(d_->qacc, m_->nv);
  for (int k = 0; k < m_->nv; ++k) d_->qfrc_applied[k] = 0.0;
  return a;
}

void MujocoOracle::integrate(const Eigen::VectorXd& tau, double dt, int steps) {
  if (model_.hasFloatingBase()) throw std::runtime_error("integrate: fixed-base models only");
  m_->opt.timestep = dt;
  m_->opt.integrator = mjINT_RK4;
  const Eigen::VectorXd f = S_ * tau;
  for (int k = 0; k < m_->nv; ++k) d_->qfrc_applied[k] = f[k];
  for (int i = 0; i < steps; ++i) mj_step(m_, d_);
  for (int k = 0; k < m_->nv; ++k) d_->qfrc_applied[k] = 0.0;
}

Eigen::VectorXd MujocoOracle::jointPositions() const {
  Eigen::VectorXd q(model_.jointCount());
  for (JointIndex j = 0; j < model_.jointCount(); ++j) q[j] = d_->qpos[qpos_adr_[j]];
  return q;
}

Eigen::VectorXd MujocoOracle::jointVelocities() const {
  Eigen::VectorXd v(model_.jointCount());
  for (JointIndex j = 0; j < model_.jointCount(); ++j) v[j] = d_->qvel[dof_adr_[j]];
  return v;
}

}  // namespace mcid::test
