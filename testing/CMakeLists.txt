# The test rig, kept out of the production libraries (headers in include/mcid/testing/):
# - mcid::testing_qp (optimization only): seeded controller-shaped QP sequences and the QP
#   benchmark behind `mcid qp bench`;
# - mcid::testing (control): the rigid-contact plant and the whole-tick benchmark behind
#   `mcid bench tick`.
# Used by tests, benchmarks and the CLI; a robot-side build needs neither.
mcid_add_module(testing_qp
  SOURCES
    src/controller_qp_sequence.cpp
    src/qp_benchmark.cpp
  PUBLIC_DEPS mcid::optimization)
mcid_add_module(testing
  SOURCES
    src/rigid_contact_plant.cpp
    src/tick_benchmark.cpp
  PUBLIC_DEPS mcid::testing_qp mcid::control)
