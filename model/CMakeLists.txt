mcid_add_module(model
  SOURCES
    src/version.cpp
    src/model.cpp
    src/urdf_parser.cpp
    src/robot_model.cpp
    src/mesh.cpp
    src/data.cpp
    src/configuration.cpp
    src/kinematics.cpp
    src/frames.cpp
    src/jacobians.cpp
    src/dynamics.cpp
    src/com.cpp
    src/centroidal.cpp
    src/all_terms.cpp
    src/collision_extent.cpp
  PUBLIC_DEPS mcid::core Eigen3::Eigen
  PRIVATE_DEPS PkgConfig::URDFDOM PkgConfig::TINYXML)
target_compile_definitions(mcid_model PRIVATE MCID_VERSION="${PROJECT_VERSION}")
