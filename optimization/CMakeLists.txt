mcid_add_module(optimization
  SOURCES
    src/dense_qp.cpp
    src/kkt.cpp
    src/qp_input_check.cpp
    src/qp_pattern.cpp
    src/qp_problem.cpp
    src/active_set_solver.cpp
    src/active_set_range_space.cpp
    src/active_set_reduction.cpp
    src/ipopt_solver.cpp
    src/qp_phase_one.cpp
    src/fallback_solver.cpp
    src/make_qp_solver.cpp
  PUBLIC_DEPS mcid::core Eigen3::Eigen
  PRIVATE_DEPS mcid_deps::suitesparse PkgConfig::IPOPT)

# Linear programs (CoM feasible regions, planning/): LpSolver with two backends, GLPK's simplex and
# mcid's dense bounded simplex.
target_sources(mcid_optimization PRIVATE src/lp_solver.cpp src/glpk_lp_solver.cpp
                                         src/dense_simplex_lp_solver.cpp)
target_link_libraries(mcid_optimization PRIVATE mcid_deps::glpk)
