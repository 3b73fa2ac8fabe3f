# Tests of the rigid-body model (mcid::model). MuJoCo is linked here only, as the oracle.
# Debian's mujoco::mujoco target lists a non-existent include directory (/usr/include/libqhull_r/),
# which CMake rejects; link the library file itself (its header is in the default include path).
find_library(MCID_MUJOCO_LIBRARY NAMES mujoco REQUIRED)
add_library(mcid_model_test_utils STATIC model_test_utils.cpp mujoco_oracle.cpp)
target_link_libraries(mcid_model_test_utils PUBLIC mcid_test_support mcid::model ${MCID_MUJOCO_LIBRARY})
target_include_directories(mcid_model_test_utils PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})

mcid_add_test(test_model_oracle SOURCES test_model_oracle.cpp LIBS mcid_model_test_utils)
mcid_add_test(test_model_parser SOURCES test_model_parser.cpp LIBS mcid_model_test_utils)
mcid_add_test(test_mesh SOURCES test_mesh.cpp LIBS mcid_model_test_utils)
mcid_add_test(test_jvrc1_model SOURCES test_jvrc1_model.cpp LIBS mcid_model_test_utils)
mcid_add_test(test_model_configuration SOURCES test_model_configuration.cpp LIBS mcid_model_test_utils)
mcid_add_test(test_model_bad_urdf SOURCES test_model_bad_urdf.cpp LIBS mcid_model_test_utils)
mcid_add_test(test_model_derivatives SOURCES test_model_derivatives.cpp LIBS mcid_model_test_utils)
mcid_add_test(test_collision_extent SOURCES test_collision_extent.cpp LIBS mcid_model_test_utils)
mcid_add_test(test_model_no_alloc SOURCES test_model_no_alloc.cpp LIBS mcid_model_test_utils)
mcid_add_test(test_model_cli SOURCES test_model_cli.cpp
              LIBS mcid_model_test_utils nlohmann_json::nlohmann_json LABELS cli)
mcid_add_test(test_spatial SOURCES test_spatial.cpp LIBS mcid::model)
