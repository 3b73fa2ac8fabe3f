// The `mcid._mcid` extension module behind `import mcid` (python/mcid/__init__.py). mcid's
// exceptions become Python exceptions carrying the same messages the CLI prints after
// "mcid <command>: error: ".
#include "bindings.hpp"

#include "mcid/config/paths.hpp"
#include "mcid/core/errors.hpp"
#include "mcid/model/version.hpp"

namespace py = pybind11;

PYBIND11_MODULE(_mcid, m) {
  m.doc() = "mcid: inverse-dynamics whole-body control without joint torque feedback";
  // Base first: pybind11 tries translators newest first, so the subclasses match before it.
  static py::exception<mcid::Error> error(m, "Error", PyExc_RuntimeError);
  static py::exception<mcid::ModelError> model_error(m, "ModelError", error.ptr());
  static py::exception<mcid::InputError> input_error(m, "InputError", error.ptr());
  static py::exception<mcid::ConfigError> config_error(m, "ConfigError", error.ptr());
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const mcid::ModelError& e) {
      model_error(e.what());
    } catch (const mcid::InputError& e) {
      input_error(e.what());
    } catch (const mcid::ConfigError& e) {
      config_error(e.what());
    } catch (const mcid::Error& e) {
      error(e.what());
    }
  });
  m.attr("__version__") = std::string(mcid::version());
  m.def("data_root", &mcid::config::dataRoot,
        "The directory holding mcid's shipped data/ and config/ (robots, scenarios, stances).");
  mcid::python::bindModel(m);
  mcid::python::bindSolvers(m);
  mcid::python::bindRuns(m);
}
