#include "mcid/optimization/qp_pattern.hpp"

#include <cs.h>  // CXSparse: declares its own C linkage

#include "mcid/core/errors.hpp"

namespace mcid {

using Eigen::Index;

QpPattern::QpPattern(Index num_variables) : n_(num_variables) {
  MCID_THROW_UNLESS(num_variables > 0, InputError,
                    "QpPattern: expected at least one variable, got ", num_variables);
}

std::vector<Index> QpPattern::range(Index first, Index count) {
  std::vector<Index> c(static_cast<std::size_t>(std::max<Index>(count, 0)));
  for (Index k = 0; k < count; ++k) c[k] = first + k;
  return c;
}

Index QpPattern::add(std::vector<QpBlock>& blocks,
                     Index& total,
                     const char* kind,
                     std::string name,
                     Index rows,
                     std::vector<Index> columns) {
  MCID_THROW_UNLESS(rows > 0, InputError, "QpPattern: ", kind, " '", name,
                    "': expected at least one row, got ", rows);
  MCID_THROW_UNLESS(!columns.empty(), InputError, "QpPattern: ", kind, " '", name,
                    "': expected at least one column");
  for (std::size_t k = 0; k < columns.size(); ++k) {
    MCID_THROW_UNLESS(columns[k] >= 0 && columns[k] < n_, InputError, "QpPattern: ", kind, " '",
                      name, "': column ", columns[k], " out of range [0, ", n_, ")");
    MCID_THROW_UNLESS(k == 0 || columns[k] > columns[k - 1], InputError, "QpPattern: ", kind, " '",
                      name, "': columns must be sorted and unique, got ", columns[k - 1], " then ",
                      columns[k]);
  }
  blocks.push_back(QpBlock{std::move(name), rows, std::move(columns), total});
  total += rows;
  return static_cast<Index>(blocks.size()) - 1;
}

Index QpPattern::addTask(std::string name, Index rows, std::vector<Index> columns, TaskForm form) {
  const Index id = add(tasks_, task_rows_, "task", std::move(name), rows, std::move(columns));
  tasks_.back().form = form;
  if (form == TaskForm::kFactored) {
    tasks_.back().first_ls_row = ls_rows_;
    ls_rows_ += rows;
  }
  return id;
}
Index QpPattern::addEqualities(std::string name, Index rows, std::vector<Index> columns) {
  return add(equalities_, eq_rows_, "equality block", std::move(name), rows, std::move(columns));
}
Index QpPattern::addInequalities(std::string name, Index rows, std::vector<Index> columns) {
  return add(inequalities_, in_rows_, "inequality block", std::move(name), rows,
             std::move(columns));
}

QpStructure QpPattern::structure() const {
  QpStructure s;
  s.num_variables = n_;
  s.num_equalities = eq_rows_;
  s.num_inequalities = in_rows_;
  s.num_ls_rows = ls_rows_;

  // H pattern = pattern(A_obᵀ A_ob) over the summed tasks ∪ diagonal (γ), with CSparse.
  Index nnz = 0;
  for (const auto& b : tasks_) nnz += b.rows * static_cast<Index>(b.columns.size());
  cs_di* T = cs_di_spalloc(static_cast<int>(std::max<Index>(task_rows_, 1)), static_cast<int>(n_),
                           static_cast<int>(nnz + n_), 1, 1);
  for (const auto& b : tasks_)
    if (b.form == TaskForm::kSummed)
      for (Index r = 0; r < b.rows; ++r)
        for (Index c : b.columns)
          cs_di_entry(T, static_cast<int>(b.first_row + r), static_cast<int>(c), 1.0);
  cs_di* A = cs_di_compress(T);
  cs_di* At = cs_di_transpose(A, 1);
  cs_di* AtA = cs_di_multiply(At, A);
  cs_di* I = cs_di_spalloc(static_cast<int>(n_), static_cast<int>(n_), static_cast<int>(n_), 1, 1);
  for (Index j = 0; j < n_; ++j) cs_di_entry(I, static_cast<int>(j), static_cast<int>(j), 1.0);
  cs_di* Ic = cs_di_compress(I);
  cs_di* H = cs_di_add(AtA, Ic, 1.0, 1.0);
  MCID_THROW_UNLESS(H != nullptr, InputError, "QpPattern: CSparse ran out of memory");
  s.H_pattern = BoolMatrix::Constant(n_, n_, false);
  for (int j = 0; j < H->n; ++j)
    for (int k = H->p[j]; k < H->p[j + 1]; ++k) s.H_pattern(H->i[k], j) = true;
  for (cs_di* m : {T, A, At, AtA, I, Ic, H}) cs_di_spfree(m);

  auto rows = [&](const std::vector<QpBlock>& blocks, Index total) {
    BoolMatrix p = BoolMatrix::Constant(total, n_, false);
    for (const auto& b : blocks)
      for (Index r = 0; r < b.rows; ++r)
        for (Index c : b.columns) p(b.first_row + r, c) = true;
    return p;
  };
  s.A_eq_pattern = rows(equalities_, eq_rows_);
  s.A_pattern = rows(inequalities_, in_rows_);
  s.A_ls_pattern = BoolMatrix::Constant(ls_rows_, n_, false);
  for (const auto& b : tasks_)
    if (b.form == TaskForm::kFactored)
      for (Index r = 0; r < b.rows; ++r)
        for (Index c : b.columns) s.A_ls_pattern(b.first_ls_row + r, c) = true;
  return s;
}

}  // namespace mcid
