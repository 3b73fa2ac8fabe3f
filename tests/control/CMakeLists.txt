mcid_add_test(test_dcm_balance SOURCES test_dcm_balance.cpp LIBS mcid::control)
mcid_add_test(test_anti_windup SOURCES test_anti_windup.cpp LIBS mcid::control)
mcid_add_test(test_torque_law SOURCES test_torque_law.cpp LIBS mcid::control)
mcid_add_test(test_integral_loop_gain SOURCES test_integral_loop_gain.cpp
              LIBS mcid::control mcid::testing mcid::config)
mcid_add_test(test_tilt_observer SOURCES test_tilt_observer.cpp LIBS mcid::control)
mcid_add_test(test_measurement_check SOURCES test_measurement_check.cpp LIBS mcid::control)
mcid_add_test(test_tasks_fd SOURCES test_tasks_fd.cpp LIBS mcid::control)
mcid_add_test(test_wbc_rigid_plant SOURCES test_wbc_rigid_plant.cpp LIBS mcid::testing mcid::config)
# The controller in Bullet through `mcid run`: a short stand by default, the scenarios `slow`.
mcid_add_test(test_wbc_bullet SOURCES test_wbc_bullet.cpp LIBS nlohmann_json::nlohmann_json mcid::bullet_sim
              LABELS cli)
# The QP's planned vertical force against the soles' (docs/control.md): two short stands.
mcid_add_test(test_vertical_force_gap SOURCES test_vertical_force_gap.cpp
              LIBS nlohmann_json::nlohmann_json mcid::bullet_sim LABELS cli)
mcid_add_test(test_wbc_bullet_slow SOURCES test_wbc_bullet_slow.cpp LIBS nlohmann_json::nlohmann_json mcid::bullet_sim
              LABELS slow TIMEOUT 1800)
mcid_add_test(test_plan_follower SOURCES test_plan_follower.cpp LIBS mcid::control mcid::config)
mcid_add_test(test_centroidal_replan SOURCES test_centroidal_replan.cpp LIBS mcid::control mcid::config)
mcid_add_test(test_imu_calibration SOURCES test_imu_calibration.cpp LIBS mcid::control)
mcid_add_test(test_joint_limits SOURCES test_joint_limits.cpp LIBS mcid::control)
mcid_add_test(test_floating_base_estimator SOURCES test_floating_base_estimator.cpp
              LIBS mcid::control mcid::testing mcid::config)
# The allocation proof over the operating range: the whole walk in Bullet (about 20 s), four
# contacts, the safe-command paths.
mcid_add_test(test_tick_no_alloc SOURCES test_tick_no_alloc.cpp
              LIBS mcid::control mcid::bullet_sim mcid::config mcid::testing)
# Issue 10.3 in closed loop: an injected primary failure answered by Ipopt; an over-budget
# fallback ending in the safe command within the budget (Bullet stand, about 10 s).
mcid_add_test(test_qp_budget_closed_loop SOURCES test_qp_budget_closed_loop.cpp
              LIBS mcid::control mcid::bullet_sim mcid::config mcid::testing)
mcid_add_test(test_qp_formulation SOURCES test_qp_formulation.cpp LIBS mcid::control)
mcid_add_test(test_contact_priority SOURCES test_contact_priority.cpp LIBS mcid::control)
mcid_add_test(test_touchdown_threshold SOURCES test_touchdown_threshold.cpp LIBS mcid::control)
