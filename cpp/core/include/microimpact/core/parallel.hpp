// The one thread pool of the project: independent tasks (the impacts of a sweep, the curves
// of `reproduce`) on all cores, each result written to its own slot, so the outcome is in
// input order and identical to a serial run.
#pragma once

#include <cstddef>
#include <functional>

namespace microimpact {

// jobs = 0 means all cores; never more threads than tasks, at least one.
unsigned resolve_jobs(unsigned jobs, std::size_t tasks);

// Runs task(i) once for every i in [0, n) on resolve_jobs(jobs, n) threads. If tasks throw,
// the exception of the lowest index is rethrown after every thread has finished.
void parallel_for(std::size_t n, unsigned jobs, const std::function<void(std::size_t)>& task);

}  // namespace microimpact
