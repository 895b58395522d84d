// microimpact._core: the extension module under the Python package microimpact
// (cpp/python/microimpact/__init__.py, docs/python.md). Thin: it makes cases through io, runs
// the core's impacts, sweeps and threshold searches without the GIL, and hands back the
// command line's numbers and words; the package turns them into Python objects, warnings and
// exceptions.
#include <pybind11/pybind11.h>

#include "py_bindings.hpp"
#include "microimpact/io/case_file.hpp"
#include "microimpact/io/messages.hpp"
#include "microimpact/study/study.hpp"

#ifndef MICROIMPACT_VERSION
#define MICROIMPACT_VERSION "unknown"
#endif

namespace py = pybind11;

PYBIND11_MODULE(_core, m) {
    m.doc() = "microimpact's core library (use the package microimpact, not this module)";
    m.attr("__version__") = MICROIMPACT_VERSION;
    m.attr("MAX_JOBS") = microimpact::study::max_jobs;  // the jobs argument's bound, study's
    // Safety nets: the bindings turn these into ValueError with the file named; none should
    // reach Python otherwise, but a ParameterError must read as the command line words it.
    py::register_exception_translator([](std::exception_ptr p) {
        try {
            if (p) std::rethrow_exception(p);
        } catch (const microimpact::ParameterError& e) {
            PyErr_SetString(PyExc_ValueError, microimpact::message(e, "").c_str());
        } catch (const microimpact::InputError& e) {
            PyErr_SetString(PyExc_ValueError, e.what());
        }
    });
    microimpact::python::bind_case(m);
    microimpact::python::bind_run(m);
    microimpact::python::bind_sweep(m);
    microimpact::python::bind_scatter(m);
    microimpact::python::bind_fit(m);
    microimpact::python::bind_reproduce(m);
}
