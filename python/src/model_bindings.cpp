// mcid.Model: a robot from its URDF, and its dynamics terms at a state as numpy arrays (the
// quantities of `mcid dynamics`, same names).
#include <string>
#include <vector>

#include "bindings.hpp"
#include <pybind11/eigen.h>
#include <pybind11/stl.h>

#include "mcid/model/all_terms.hpp"
#include "mcid/model/configuration.hpp"
#include "mcid/model/data.hpp"
#include "mcid/model/model.hpp"
#include "mcid/model/urdf_parser.hpp"

namespace py = pybind11;

namespace mcid::python {

namespace {

Model loadModel(const std::string& urdf, bool floating_base, const Eigen::Vector3d& gravity) {
  UrdfOptions options;
  options.floating_base = floating_base;
  options.gravity = gravity;
  return buildModelFromUrdf(urdf, options);
}

std::vector<std::string> frameNames(const Model& model) {
  std::vector<std::string> names;
  for (const Frame& f : model.frames()) names.push_back(f.name);
  return names;
}

/// Every term of computeAllTerms at (q, v), as a dict of numpy arrays.
py::dict dynamics(const Model& model,
                  const Eigen::VectorXd& q,
                  const Eigen::VectorXd& v,
                  const std::vector<std::string>& frame_names) {
  checkConfiguration(model, q, "q");
  checkVelocity(model, v, "v");
  std::vector<FrameIndex> frames;
  for (const std::string& name : frame_names) frames.push_back(model.frameIndex(name, "frames"));
  Data data(model, frames);
  {
    py::gil_scoped_release release;
    computeAllTerms(model, data, q, v);
  }
  py::dict out;
  out["M"] = data.M;
  out["C"] = data.C;
  out["h"] = data.h;
  out["g"] = data.g;
  out["total_mass"] = data.mass;
  out["com"] = Eigen::VectorXd(data.com_position);
  out["com_velocity"] = Eigen::VectorXd(data.com_velocity);
  out["J_com"] = Eigen::MatrixXd(data.J_com);
  out["Jdot_com_v"] = Eigen::VectorXd(data.Jdot_com_v);
  out["A_c"] = Eigen::MatrixXd(data.A_c);
  out["Adot_c_v"] = Eigen::VectorXd(data.Adot_c_v);
  out["centroidal_momentum"] = Eigen::VectorXd(data.centroidal_momentum);
  out["com_inertia"] = Eigen::MatrixXd(data.com_inertia);
  py::dict frame_terms;
  for (const FrameKinematics& f : data.frames) {
    py::dict d;
    d["position"] = Eigen::VectorXd(f.pose.translation);
    d["rotation"] = Eigen::MatrixXd(f.pose.rotation);
    d["velocity"] = Eigen::VectorXd(f.velocity);
    d["J"] = Eigen::MatrixXd(f.J);
    d["Jdot_v"] = Eigen::VectorXd(f.Jdot_v);
    frame_terms[py::str(model.frame(f.frame).name)] = d;
  }
  out["frames"] = frame_terms;
  return out;
}

}  // namespace

void bindModel(py::module_& m) {
  py::class_<Model>(m, "Model", R"doc(
A robot's rigid-body model, read from its URDF.

q = [p_B (3); quaternion x, y, z, w (4); joint positions], v = [v_B; ω_B (world frame);
joint velocities], joints in model order (``joint_names``). With floating_base=False,
q and v are the joint positions and velocities only.)doc")
      .def(py::init(&loadModel), py::arg("urdf"), py::arg("floating_base") = true,
           py::arg("gravity") = Eigen::Vector3d(0.0, 0.0, -mcid::kDefaultGravity),
           "Reads the URDF file (mcid.ModelError naming the file and element on bad input).")
      .def_property_readonly("name", &Model::name)
      .def_property_readonly("nq", &Model::nq)
      .def_property_readonly("nv", &Model::nv)
      .def_property_readonly("floating_base", &Model::hasFloatingBase)
      .def_property_readonly("total_mass", &Model::totalMass)
      .def_property_readonly("gravity", [](const Model& model) { return model.gravity(); })
      .def_property_readonly("joint_names", &Model::jointNames)
      .def_property_readonly("frame_names", &frameNames)
      .def_property_readonly("lower_position_limits", &Model::lowerPositionLimits)
      .def_property_readonly("upper_position_limits", &Model::upperPositionLimits)
      .def_property_readonly("velocity_limits", &Model::velocityLimits)
      .def_property_readonly("effort_limits", &Model::effortLimits)
      .def("joint_index",
           [](const Model& model, const std::string& name) { return model.jointIndex(name); })
      .def(
          "integrate",
          [](const Model& model, const Eigen::VectorXd& q, const Eigen::VectorXd& v, double dt) {
            checkConfiguration(model, q, "q");
            checkVelocity(model, v, "v");
            return integrate(model, q, v, dt);
          },
          py::arg("q"), py::arg("v"), py::arg("dt") = 1.0,
          "q ⊕ v·dt: the configuration reached from q after dt at constant v.")
      .def("neutral_configuration", &neutralConfiguration,
           "Base at the origin, identity orientation, every joint at 0.")
      .def("dynamics", &dynamics, py::arg("q"), py::arg("v"),
           py::arg("frames") = std::vector<std::string>{},
           R"doc(The dynamics terms at (q, v), as a dict of numpy arrays:
M, C, h, g (M(q) v̇ + C(q, v) v + g(q) = τ + τ_ext, eq. 2), com, com_velocity, J_com,
Jdot_com_v, A_c, Adot_c_v, centroidal_momentum, com_inertia, total_mass, and
frames: {name: {position, rotation, velocity, J (6 × nv, linear rows first), Jdot_v}} for
the frames asked for. mcid.InputError on wrong sizes, NaN, a non-unit quaternion;
mcid.ModelError on an unknown frame.)doc")
      .def("__repr__", [](const Model& model) {
        return "<mcid.Model '" + model.name() + "': nq=" + std::to_string(model.nq()) +
               ", nv=" + std::to_string(model.nv()) + ">";
      });
}

}  // namespace mcid::python
