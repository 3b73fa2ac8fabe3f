# White-box tests (test_friction_constraint, test_contact_compliance) include the module's private
# headers and link Bullet themselves.
set(MCID_BULLET_SIM_PRIVATE ${PROJECT_SOURCE_DIR}/bullet_sim/src)

mcid_add_test(test_bullet_friction SOURCES test_friction_constraint.cpp
              LIBS mcid::bullet_sim PkgConfig::BULLET)
target_include_directories(test_bullet_friction PRIVATE ${MCID_BULLET_SIM_PRIVATE})
mcid_add_test(test_bullet_contact_compliance SOURCES test_contact_compliance.cpp
              LIBS mcid::bullet_sim PkgConfig::BULLET)
target_include_directories(test_bullet_contact_compliance PRIVATE ${MCID_BULLET_SIM_PRIVATE})
mcid_add_test(test_bullet_world_builders SOURCES test_world_builders.cpp LIBS mcid::bullet_sim)
mcid_add_test(test_bullet_robot SOURCES test_bullet_robot.cpp
              LIBS mcid::bullet_sim mcid::config PkgConfig::BULLET)
target_include_directories(test_bullet_robot PRIVATE ${MCID_BULLET_SIM_PRIVATE})
mcid_add_test(test_plant_sensors SOURCES test_plant_sensors.cpp LIBS mcid::bullet_sim mcid::config)
mcid_add_test(test_plant_realism SOURCES test_plant_realism.cpp LIBS mcid::bullet_sim mcid::config)
mcid_add_test(test_plant_dynamics SOURCES test_plant_dynamics.cpp LIBS mcid::bullet_sim mcid::config)
# The plant's armature against MuJoCo's (tests/model's oracle).
mcid_add_test(test_plant_armature SOURCES test_plant_armature.cpp
              LIBS mcid::bullet_sim mcid::config mcid_model_test_utils)
mcid_add_test(test_joint_hold_controller SOURCES test_joint_hold_controller.cpp LIBS mcid::bullet_sim mcid::config)
mcid_add_test(test_scenario_loader SOURCES test_scenario_loader.cpp LIBS mcid::config)
# `mcid run` end to end; the 10 s and 5 s stands are `slow` (excluded from the default set).
mcid_add_test(test_cmd_run SOURCES test_cmd_run.cpp LIBS nlohmann_json::nlohmann_json mcid::bullet_sim
              LABELS cli)
# One label only: mcid_add_test passes LABELS through gtest_discover_tests PROPERTIES, where a
# list "cli;slow" splits into separate arguments and loses `slow`.
mcid_add_test(test_cmd_run_slow SOURCES test_cmd_run_slow.cpp LIBS nlohmann_json::nlohmann_json mcid::bullet_sim
              LABELS slow)
# Section 5.1 b, c: the uneven floor on one seed, the scaffold's arm-guardrail contacts (slow).
mcid_add_test(test_collision_walks_slow SOURCES test_collision_walks_slow.cpp
              LIBS nlohmann_json::nlohmann_json mcid::bullet_sim LABELS slow TIMEOUT 1800)
mcid_add_test(test_log_file SOURCES test_log_file.cpp LIBS mcid::bullet_sim)
mcid_add_test(test_unexpected_contacts SOURCES test_unexpected_contacts.cpp
              LIBS mcid::bullet_sim mcid::config)
mcid_add_test(test_cmd_clearance SOURCES test_cmd_clearance.cpp LIBS nlohmann_json::nlohmann_json mcid::bullet_sim
              LABELS cli)
mcid_add_test(test_hull_collision SOURCES test_hull_collision.cpp LIBS mcid::bullet_sim)
# JVRC-1 through `mcid run`: short runs by default, its scenarios `slow`.
mcid_add_test(test_jvrc1_scenarios SOURCES test_jvrc1_scenarios.cpp
              LIBS nlohmann_json::nlohmann_json mcid::bullet_sim LABELS cli)
mcid_add_test(test_jvrc1_scenarios_slow SOURCES test_jvrc1_scenarios_slow.cpp
              LIBS nlohmann_json::nlohmann_json mcid::bullet_sim LABELS slow TIMEOUT 1800)
# Issue 11.3's contact-consistency options compared on the quadruple stance, `slow`.
mcid_add_test(test_contact_consistency_slow SOURCES test_contact_consistency_slow.cpp
              LIBS nlohmann_json::nlohmann_json mcid::bullet_sim LABELS slow TIMEOUT 900)
# Section 5.2's multi-contact walk and its pushes (issue 11), `slow`.
mcid_add_test(test_multi_contact_walk_slow SOURCES test_multi_contact_walk_slow.cpp
              LIBS nlohmann_json::nlohmann_json mcid::bullet_sim mcid::config LABELS slow TIMEOUT 3600)
