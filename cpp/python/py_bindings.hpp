// The parts of the extension module microimpact._core, one file each (module.cpp puts them
// together): the case (py_case.cpp), one impact and the checks (py_run.cpp), sweeps and
// thresholds (py_sweep.cpp), the scatter of a material (py_scatter.cpp), the fit to COR data
// (py_fit.cpp), the paper's curves and trajectories (py_reproduce.cpp).
#pragma once

#include <pybind11/pybind11.h>

namespace microimpact::python {

namespace py = pybind11;

void bind_case(py::module_& m);
void bind_run(py::module_& m);
void bind_sweep(py::module_& m);
void bind_scatter(py::module_& m);
void bind_fit(py::module_& m);
void bind_reproduce(py::module_& m);

}  // namespace microimpact::python
