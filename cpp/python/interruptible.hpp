// Long work without the GIL that Ctrl-C can stop (docs/python.md): the work runs on a thread
// of its own while the calling thread waits without the GIL and, a few times a second, takes
// it to run Python's signal handlers (they run on the main thread only, so a worker of a
// sweep could not) and to report progress. A KeyboardInterrupt, or any exception of the
// progress callback, raises the stop flag: the work starts no new impact, the impacts under
// way finish, and the exception is raised once the work has ended.
#pragma once

#include <atomic>
#include <cstddef>
#include <functional>
#include <stdexcept>

#include <pybind11/pybind11.h>

namespace microimpact::python {

namespace py = pybind11;

// What the work sees: the stop flag to test before each impact, and a count of the impacts
// done for the progress callback.
struct WorkState {
    std::atomic<bool> stop{false};
    std::atomic<std::size_t> done{0};
};

// Thrown by the work when it sees the stop flag: it ends the work; the caller then raises the
// exception that stopped it.
class Stopped : public std::runtime_error {
public:
    Stopped() : std::runtime_error("stopped") {}
};

// Runs work(state) as described above; `progress` (None, or a callable taking done and total)
// is called with the GIL whenever the count has moved, and once at the end, also after Ctrl-C
// (with the impacts done; not after an exception of the callback itself). Called with the
// GIL held; rethrows what stopped the work, else any exception of the work.
void run_interruptible(const std::function<void(WorkState&)>& work, std::size_t total, const py::object& progress);

}  // namespace microimpact::python
