#pragma once
// The pieces of the `mcid` Python module (module.cpp), one file per job.

#include <pybind11/pybind11.h>

namespace mcid::python {

void bindModel(pybind11::module_& m);    ///< Model, dynamics terms as numpy arrays
void bindSolvers(pybind11::module_& m);  ///< solve_qp, feasible_region
void bindRuns(pybind11::module_& m);     ///< run, read_log, bench_tick

}  // namespace mcid::python
