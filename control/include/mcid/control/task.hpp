#pragma once
// A QP task (paper section 3.2): rows A_ob,t x ≈ b_ob,t with a weight and a per-row mask, over
// either the acceleration part α̇ (nv columns) or the generator part ρ of x = [α̇; ρ] (eq. 14).
// A task owns its gains, weight, mask and the storage of its (A, b); concrete tasks fill them in
// their own update(...), whose inputs differ from task to task. Tasks never see the solver: the
// formulation (qp_formulation.hpp) maps every block into the QP.
//
// Weighting: the task contributes ½ Σ_i w m_i (A_i x − b_i)² to the cost, w the weight of
// Table 2 and m_i the mask entry of row i; i.e. 𝒲_t = diag(√(w m)) in eq. 14.

#include <string>

#include <Eigen/Core>

namespace mcid {

enum class TaskSpace {
  kAcceleration,  ///< columns of α̇ (nv)
  kWrench,        ///< columns of ρ (every contact generator)
};

struct PdGains {
  double kp = 0.0;
  double kd = 0.0;
};

class Task {
 public:
  Task(std::string name,
       TaskSpace space,
       int rows,
       int cols,
       double weight,
       const Eigen::VectorXd& mask);
  virtual ~Task() = default;
  Task(const Task&) = delete;
  Task& operator=(const Task&) = delete;

  const std::string& name() const { return name_; }
  TaskSpace space() const { return space_; }
  int rows() const { return static_cast<int>(A_.rows()); }
  int cols() const { return static_cast<int>(A_.cols()); }

  double weight() const { return weight_; }
  /// Run-time weight (ramps); the mask is fixed at construction.
  void setWeight(double weight) { weight_ = weight; }
  const Eigen::VectorXd& mask() const { return mask_; }
  bool enabled() const { return enabled_ && weight_ > 0.0; }
  void setEnabled(bool enabled) { enabled_ = enabled; }

  const Eigen::MatrixXd& A() const { return A_; }
  const Eigen::VectorXd& b() const { return b_; }

 protected:
  Eigen::MatrixXd A_;
  Eigen::VectorXd b_;

 private:
  std::string name_;
  TaskSpace space_;
  double weight_;
  Eigen::VectorXd mask_;
  bool enabled_ = true;
};

}  // namespace mcid
