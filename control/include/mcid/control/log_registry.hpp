#pragma once
// Named, read-only views on signals, registered once; sampled every tick without allocating.
// Components register the storage they own (it must outlive the registry and never be resized);
// the closed-loop harness samples the registry into its log each tick.

#include <string>
#include <vector>

#include <Eigen/Core>

namespace mcid {

class LogRegistry {
 public:
  /// One scalar signal.
  void addScalar(const std::string& name, const double* value);
  /// A vector signal of `size` contiguous doubles; columns are named `<name>_<label>` with the
  /// given labels (e.g. {"x","y","z"}), or `<name>_<i>` when labels is empty.
  void addVector(const std::string& name,
                 const double* data,
                 int size,
                 const std::vector<std::string>& labels = {});
  template <class Derived>
  void addVector(const std::string& name,
                 const Eigen::PlainObjectBase<Derived>& v,
                 const std::vector<std::string>& labels = {}) {
    addVector(name, v.data(), static_cast<int>(v.size()), labels);
  }

  int size() const { return static_cast<int>(sources_.size()); }
  const std::vector<std::string>& names() const { return names_; }

  /// Copies the current value of every signal into `row` (size() doubles). Never allocates.
  void sample(double* row) const;

 private:
  std::vector<std::string> names_;
  std::vector<const double*> sources_;
};

}  // namespace mcid
