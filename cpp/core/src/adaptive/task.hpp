// Task<T>: a C++20 coroutine of the adaptive mode's integration (an impact, its phases, an
// accepted step, an event's location), so that the integration of a batched impact can pause
// at each trial step and the lanes' trial steps run together (adaptive_lanes.cpp).
// A task starts when it is awaited (or start()ed by the driver) and runs until it returns or
// its innermost trial step waits for the lanes; when it returns, the coroutine that awaited it
// goes on, or, for the outermost, the driver. Alone (one impact, GSL's step) nothing waits:
// start() runs the whole impact.
// Internal to the core library.
#pragma once

#include <coroutine>
#include <exception>
#include <optional>
#include <utility>

namespace microimpact::adaptive {

template <typename T>
class [[nodiscard]] Task {
public:
    struct promise_type;
    using Handle = std::coroutine_handle<promise_type>;

    // At the end: on to the awaiting coroutine, or back to the driver.
    struct ToCaller {
        bool await_ready() noexcept { return false; }
        std::coroutine_handle<> await_suspend(Handle h) noexcept { return h.promise().caller; }
        void await_resume() noexcept {}
    };

    struct promise_type {
        std::optional<T> value;
        std::exception_ptr error;
        std::coroutine_handle<> caller = std::noop_coroutine();
        Task get_return_object() { return Task(Handle::from_promise(*this)); }
        std::suspend_always initial_suspend() noexcept { return {}; }
        ToCaller final_suspend() noexcept { return {}; }
        void return_value(T v) { value.emplace(std::move(v)); }
        void unhandled_exception() { error = std::current_exception(); }
    };

    Task(Task&& other) noexcept : h_(std::exchange(other.h_, {})) {}
    Task& operator=(Task&&) = delete;
    ~Task() {
        if (h_) h_.destroy();
    }

    // co_await task: run it now, come back here when it returns.
    bool await_ready() const noexcept { return false; }
    std::coroutine_handle<> await_suspend(std::coroutine_handle<> caller) noexcept {
        h_.promise().caller = caller;
        return h_;
    }
    T await_resume() { return result(); }

    // The driver's side: run the outermost task up to its first wait, see whether it ended,
    // take its result (rethrowing what it threw).
    void start() { h_.resume(); }
    bool done() const { return h_.done(); }
    T result() {
        if (h_.promise().error) std::rethrow_exception(h_.promise().error);
        return std::move(*h_.promise().value);
    }

private:
    explicit Task(Handle h) : h_(h) {}
    Handle h_;
};

}  // namespace microimpact::adaptive
