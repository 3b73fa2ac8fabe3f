# mcid::core — below every other module: the error types and their message helpers, the shared
# Eigen aliases and the enum-name helper. Depends on Eigen and the standard library only.
mcid_add_module(core
  SOURCES
    src/errors.cpp
  PUBLIC_DEPS Eigen3::Eigen)
