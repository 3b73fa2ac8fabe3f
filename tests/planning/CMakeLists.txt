mcid_add_test(test_feasible_region SOURCES test_feasible_region.cpp
              LIBS mcid::planning mcid_deps::glpk)
mcid_add_test(test_com_trajectory SOURCES test_com_trajectory.cpp
              LIBS mcid::planning mcid::config)
mcid_add_test(test_contact_plan SOURCES test_contact_plan.cpp LIBS mcid::planning mcid::config)
mcid_add_test(test_swing_trajectory SOURCES test_swing_trajectory.cpp LIBS mcid::planning mcid::config)
mcid_add_test(test_plan_clock SOURCES test_plan_clock.cpp LIBS mcid::planning mcid::config)
mcid_add_test(test_support_region SOURCES test_support_region.cpp LIBS mcid::planning)
mcid_add_test(test_plan_regions SOURCES test_plan_regions.cpp LIBS mcid::planning mcid::config)
mcid_add_test(test_planning_loaders SOURCES test_planning_loaders.cpp LIBS mcid::config)
mcid_add_test(test_cli_cfr SOURCES test_cli_cfr.cpp LIBS nlohmann_json::nlohmann_json LABELS cli)
mcid_add_test(test_torque_limited_region SOURCES test_torque_limited_region.cpp
              LIBS mcid::planning mcid::config mcid_deps::glpk)
mcid_add_test(test_stance_posture SOURCES test_stance_posture.cpp LIBS mcid::planning mcid::config)
mcid_add_test(test_plan_feasibility SOURCES test_plan_feasibility.cpp LIBS mcid::planning mcid::config)
mcid_add_test(test_com_trajectory_problem SOURCES test_com_trajectory_problem.cpp
              LIBS mcid::planning mcid::config)
