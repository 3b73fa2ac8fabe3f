# mcid::planning — contact plans, ZMP/CoM/DCM references, swing trajectories, the plan clock and
# CoM feasible regions. NLopt (CoM optimiser) stays private; the region LPs go through
# mcid::optimization's LpSolver (GLPK).
mcid_add_module(planning
  SOURCES
    src/contact_surface.cpp
    src/polygon.cpp
    src/feasible_region.cpp
    src/contact_plan.cpp
    src/centroidal_reference.cpp
    src/com_trajectory_problem.cpp
    src/com_trajectory_optimizer.cpp
    src/swing_trajectory.cpp
    src/plan_clock.cpp
    src/support_region.cpp
    src/centroidal_replanner.cpp
    src/hold_plan.cpp
    src/stance_posture.cpp
    src/joint_torque_limits.cpp
    src/plan_feasibility.cpp
  PUBLIC_DEPS mcid::model mcid::optimization
  PRIVATE_DEPS PkgConfig::NLOPT)
# The plot script of `mcid cfr --png`, found through mcid::config::dataRoot() at run time.
install(PROGRAMS scripts/plot_cfr.py DESTINATION ${CMAKE_INSTALL_DATADIR}/mcid/planning/scripts)
