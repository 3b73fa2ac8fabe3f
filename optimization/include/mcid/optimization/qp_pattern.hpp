#pragma once
// The fixed structure of the QP of eq. 14 over x = [α̇; ρ]: weighted least-squares task blocks
// (A_ob,t, b_ob,t, W_t) and equality / two-sided inequality row blocks, each touching a fixed set
// of columns (a task touches only α̇ columns, or only the ρ columns of its contacts). Built once;
// QpProblem then holds the values, rewritten in place every tick.

#include <string>
#include <vector>

#include <Eigen/Core>

#include "mcid/core/enum_names.hpp"
#include "mcid/optimization/qp_structure.hpp"

namespace mcid {

/// How a task enters the QP handed to the solvers.
enum class TaskForm {
  kSummed,    ///< AᵀW²A and −AᵀW²b summed into H and g (the default)
  kFactored,  ///< kept as the rows W A, W b of DenseQp::A_ls, b_ls, never summed into H: for
              ///< weights that dwarf the others and γ (Table 2's 1e10 CoM task)
};
MCID_ENUM_NAMES(TaskForm, {TaskForm::kSummed, "summed"}, {TaskForm::kFactored, "factored"});

struct QpBlock {
  std::string name;
  Eigen::Index rows = 0;
  std::vector<Eigen::Index> columns;  ///< sorted, unique
  Eigen::Index first_row = 0;         ///< offset among the rows of its kind
  TaskForm form = TaskForm::kSummed;  ///< tasks only
  Eigen::Index first_ls_row = -1;     ///< factored tasks: offset among the rows of A_ls
};

class QpPattern {
 public:
  explicit QpPattern(Eigen::Index num_variables);

  /// Each returns the block's id within its kind. Throws InputError naming the block on empty
  /// or out-of-range, unsorted or repeated columns.
  Eigen::Index addTask(std::string name,
                       Eigen::Index rows,
                       std::vector<Eigen::Index> columns,
                       TaskForm form = TaskForm::kSummed);
  Eigen::Index addEqualities(std::string name,
                             Eigen::Index rows,
                             std::vector<Eigen::Index> columns);
  Eigen::Index addInequalities(std::string name,
                               Eigen::Index rows,
                               std::vector<Eigen::Index> columns);

  /// {first, first + 1, ..., first + count − 1}
  static std::vector<Eigen::Index> range(Eigen::Index first, Eigen::Index count);

  Eigen::Index numVariables() const { return n_; }
  Eigen::Index numTaskRows() const { return task_rows_; }
  /// Rows of the factored tasks (DenseQp::A_ls).
  Eigen::Index numFactoredRows() const { return ls_rows_; }
  Eigen::Index numEqualities() const { return eq_rows_; }
  Eigen::Index numInequalities() const { return in_rows_; }
  const std::vector<QpBlock>& tasks() const { return tasks_; }
  const std::vector<QpBlock>& equalities() const { return equalities_; }
  const std::vector<QpBlock>& inequalities() const { return inequalities_; }

  /// Structural nonzeros: H = Σ AᵀW²A + γI over the summed tasks, computed symbolically with
  /// CSparse; constraint and least-squares rows from their blocks.
  QpStructure structure() const;

 private:
  Eigen::Index add(std::vector<QpBlock>& blocks,
                   Eigen::Index& total,
                   const char* kind,
                   std::string name,
                   Eigen::Index rows,
                   std::vector<Eigen::Index> columns);

  Eigen::Index n_;
  Eigen::Index task_rows_ = 0, eq_rows_ = 0, in_rows_ = 0, ls_rows_ = 0;
  std::vector<QpBlock> tasks_, equalities_, inequalities_;
};

}  // namespace mcid
