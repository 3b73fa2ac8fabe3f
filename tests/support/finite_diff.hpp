#pragma once
// The finite-difference oracle of every test: central differences of a function of one real
// parameter, their Richardson extrapolation, and the derivative along the configuration
// manifold's flow q(t) = q ⊕ α t (the quaternion base integrated exactly by mcid::integrate).
// Each test states its own tolerance next to its call. Steps: a central difference has error
// O(h²) + O(ε/h), best near h ≈ ε^(1/3) ≈ 6e-6; the Richardson form has O(h⁴) + O(ε/h), best
// near h ≈ ε^(1/5) ≈ 1e-3.

#include <type_traits>

#include <Eigen/Core>

#include "mcid/model/configuration.hpp"
#include "mcid/model/model.hpp"

namespace mcid::test {

/// (f(h) − f(−h)) / 2h ≈ f′(0), error O(h²). f: double → a number or an Eigen matrix.
template <class F>
auto centralDifference(const F& f, double h = 6e-6) {
  using R = std::decay_t<std::invoke_result_t<const F&, double>>;
  const R plus = f(h);
  const R minus = f(-h);
  return R((plus - minus) / (2.0 * h));
}

/// (4 D(h/2) − D(h)) / 3 with D the central difference: f′(0) with error O(h⁴).
template <class F>
auto richardsonDifference(const F& f, double h = 1e-3) {
  using R = std::decay_t<std::invoke_result_t<const F&, double>>;
  const R coarse = centralDifference(f, h);
  const R fine = centralDifference(f, h / 2.0);
  return R((4.0 * fine - coarse) / 3.0);
}

/// d/dt g(q ⊕ α t) at t = 0 by a central difference (error O(h²)). g: configuration → result.
template <class G>
auto flowDerivative(const Model& model,
                    const Eigen::VectorXd& q,
                    const Eigen::VectorXd& alpha,
                    const G& g,
                    double h = 1e-5) {
  return centralDifference([&](double t) { return g(integrate(model, q, alpha, t)); }, h);
}

/// The same derivative by Richardson extrapolation (error O(h⁴)), for tight tolerances.
template <class G>
auto flowDerivativeRichardson(const Model& model,
                              const Eigen::VectorXd& q,
                              const Eigen::VectorXd& alpha,
                              const G& g,
                              double h = 1e-3) {
  return richardsonDifference([&](double t) { return g(integrate(model, q, alpha, t)); }, h);
}

}  // namespace mcid::test
