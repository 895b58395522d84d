#include "interruptible.hpp"

#include <chrono>
#include <condition_variable>
#include <exception>
#include <limits>
#include <mutex>
#include <thread>

namespace microimpact::python {
namespace {

// How often the waiting thread looks at signals and progress: Ctrl-C is seen within this
// (then the impacts under way finish), and a progress callback is called at most this often.
constexpr auto poll_interval = std::chrono::milliseconds(100);

// What a poll found that asks the work to stop, and whether it came from the callback.
struct StopRequest {
    std::exception_ptr error;
    bool from_callback = false;
};

// With the GIL: Python's signal handlers, then the progress callback if the count has moved.
StopRequest poll(const WorkState& state, std::size_t total, const py::object& progress, std::size_t& reported) {
    const py::gil_scoped_acquire gil;
    try {
        if (PyErr_CheckSignals() != 0) throw py::error_already_set();
    } catch (...) {
        return {std::current_exception(), false};
    }
    try {
        const std::size_t done = state.done.load();
        if (!progress.is_none() && done != reported) {
            reported = done;
            progress(done, total);
        }
    } catch (...) {
        return {std::current_exception(), true};
    }
    return {};
}

}  // namespace

void run_interruptible(const std::function<void(WorkState&)>& work, std::size_t total, const py::object& progress) {
    WorkState state;
    StopRequest stopped_by;
    std::exception_ptr failure;
    std::size_t reported = std::numeric_limits<std::size_t>::max();  // the first poll reports 0 done
    {
        const py::gil_scoped_release nogil;
        std::mutex mutex;
        std::condition_variable finished_cv;
        bool finished = false;
        std::thread worker([&] {
            try {
                work(state);
            } catch (...) {
                failure = std::current_exception();
            }
            {
                const std::lock_guard lock(mutex);
                finished = true;
            }
            finished_cv.notify_all();
        });
        std::unique_lock lock(mutex);
        while (!finished_cv.wait_for(lock, poll_interval, [&] { return finished; })) {
            if (stopped_by.error) continue;  // stopping: wait for the impacts under way
            lock.unlock();
            stopped_by = poll(state, total, progress, reported);
            if (stopped_by.error) state.stop = true;
            lock.lock();
        }
        lock.unlock();
        worker.join();
    }
    const bool report_end = !progress.is_none() && !stopped_by.from_callback && state.done.load() != reported;
    if (stopped_by.error) {
        // Where Ctrl-C stopped the work, the impacts under way included; what stopped it is
        // what is raised, whatever the callback does now.
        if (report_end) {
            try {
                progress(state.done.load(), total);
            } catch (const py::error_already_set&) {
                // the exception of Ctrl-C is the one to raise
            }
        }
        std::rethrow_exception(stopped_by.error);
    }
    if (failure) std::rethrow_exception(failure);
    if (report_end) progress(state.done.load(), total);
}

}  // namespace microimpact::python
