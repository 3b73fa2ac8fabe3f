# mcid::bullet_sim — the Bullet plant and the closed-loop harness. Bullet (float64) stays private:
# no public header includes it.
mcid_add_module(bullet_sim
  SOURCES
    src/joint_friction.cpp
    src/joint_constraint.cpp
    src/joint_row_solver.cpp
    src/tree_mass_inverse.cpp
    src/bullet_world.cpp
    src/world_builders.cpp
    src/bullet_robot.cpp
    src/contact_sensing.cpp
    src/unexpected_contacts.cpp
    src/plant.cpp
    src/model_error.cpp
    src/scenario.cpp
    src/initial_configuration.cpp
    src/log_file.cpp
    src/csv_log.cpp
    src/hdf5_log.cpp
    src/run_evaluator.cpp
    src/closed_loop.cpp
  PUBLIC_DEPS mcid::control
  PRIVATE_DEPS PkgConfig::BULLET hdf5::hdf5 ZLIB::ZLIB Threads::Threads)
