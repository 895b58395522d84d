#include "microimpact/core/parallel.hpp"

#include <algorithm>
#include <atomic>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

namespace microimpact {

unsigned resolve_jobs(unsigned jobs, std::size_t tasks) {
    if (jobs == 0) jobs = std::max(1u, std::thread::hardware_concurrency());
    return static_cast<unsigned>(std::clamp<std::size_t>(tasks, 1, jobs));
}

void parallel_for(std::size_t n, unsigned jobs, const std::function<void(std::size_t)>& task) {
    // Only the exception of the lowest index is kept: memory does not grow with n.
    std::exception_ptr first_error;
    std::size_t first_index = n;
    std::mutex error_mutex;
    std::atomic<std::size_t> next{0};
    auto work = [&] {
        for (std::size_t i; (i = next.fetch_add(1)) < n;) {
            try {
                task(i);
            } catch (...) {
                const std::lock_guard lock(error_mutex);
                if (i < first_index) {
                    first_index = i;
                    first_error = std::current_exception();
                }
            }
        }
    };
    const unsigned threads = resolve_jobs(jobs, n);
    if (threads == 1) {
        work();
    } else {
        std::vector<std::jthread> workers;
        for (unsigned j = 0; j < threads; ++j) workers.emplace_back(work);
    }  // jthreads join here
    if (first_error) std::rethrow_exception(first_error);
}

}  // namespace microimpact
