#pragma once
// Long native calls from Python (grounding, search, a robot's goal agenda) and Ctrl-C.
//
// Python runs signal handlers only in the main thread and only when it holds the GIL, so a
// native call that holds it released for minutes would ignore Ctrl-C until it returns. Such
// calls therefore run on a native worker thread while the calling thread waits in 20 ms
// slices; between slices it takes the GIL and calls PyErr_CheckSignals() (pybind11's advice
// for long native calls). A pending KeyboardInterrupt raises the stop flag that the grounder
// and the search poll, the worker ends within milliseconds, and the interrupt is re-raised. A
// StopToken lets Python code stop calls running in other threads the same way.

#include <pybind11/pybind11.h>

#include "actmap/errors.hpp"
#include "actmap/planning/search/solve.hpp"

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <exception>
#include <memory>
#include <mutex>
#include <optional>
#include <stdexcept>
#include <string>
#include <thread>
#include <type_traits>

namespace actmap::bindings {

namespace py = pybind11;

/// A stop switch Python code can flip from any thread (actmap.planning.StopToken).
struct StopToken {
    std::atomic<bool> stopped{false};
};
using StopTokenPtr = std::shared_ptr<StopToken>;

/// Python's main thread (the only one that runs signal handlers), set when the module loads.
inline unsigned long g_main_thread = 0;

/// Runs `fn(stop_flag)` on a worker thread with the GIL released, polling for Ctrl-C (main
/// thread only) and `token` every 20 ms; see the top of this file. Exceptions of `fn` are
/// rethrown here; a KeyboardInterrupt (or any error a signal handler raised) wins over them.
/// `fn` owns everything it uses (captures by value): after an interrupt or a token stop the
/// worker gets 200 ms to end; past that (unwinding a huge half-built task frees memory for
/// seconds) it is detached and finishes freeing on its own while the interrupt (or, for a
/// token, a PlanningError) propagates.
template <typename F>
auto run_interruptible(const StopTokenPtr& token, F fn)
    -> std::invoke_result_t<F&, const std::atomic<bool>*> {
    using Result = std::invoke_result_t<F&, const std::atomic<bool>*>;
    struct State {
        explicit State(F f) : fn(std::move(f)) {}
        F fn;
        std::atomic<bool> stop{false};
        std::mutex mutex;
        std::condition_variable cv;
        bool done = false;
        std::optional<Result> result;
        std::exception_ptr error;
    };
    auto state = std::make_shared<State>(std::move(fn));
    state->stop = token && token->stopped.load(); // stopped already: the call ends at once
    std::optional<py::error_already_set> interrupt;
    const bool main_thread = PyThread_get_thread_ident() == g_main_thread;
    bool finished = false, token_stopped = false;
    {
        py::gil_scoped_release release;
        std::thread worker([state] {
            try {
                state->result.emplace(state->fn(&state->stop));
            } catch (...) {
                state->error = std::current_exception();
            }
            {
                std::lock_guard<std::mutex> lock(state->mutex);
                state->done = true;
            }
            state->cv.notify_all();
        });
        std::unique_lock<std::mutex> lock(state->mutex);
        auto is_done = [&] { return state->done; };
        while (!state->cv.wait_for(lock, std::chrono::milliseconds(20), is_done)) {
            if (token && token->stopped.load()) {
                state->stop = true;
                token_stopped = !state->cv.wait_for(lock, std::chrono::milliseconds(200), is_done);
                break;
            }
            if (main_thread && !interrupt) {
                lock.unlock();
                {
                    py::gil_scoped_acquire gil;
                    if (PyErr_CheckSignals() != 0) {
                        interrupt.emplace(); // fetches (and clears) the pending exception
                        state->stop = true;
                    }
                }
                lock.lock();
                if (interrupt) {
                    state->cv.wait_for(lock, std::chrono::milliseconds(200), is_done);
                    break;
                }
            }
        }
        finished = state->done;
        lock.unlock();
        if (finished)
            worker.join();
        else
            worker.detach(); // only after a stop; it owns what it touches (`state`)
    }
    if (interrupt)
        throw std::move(*interrupt);
    if (token_stopped)
        throw PlanningError("stopped on request (the native call frees its memory in the "
                            "background)");
    if (state->error)
        std::rethrow_exception(state->error);
    return std::move(*state->result);
}

/// The SolveOptions of the Python API's arguments (limits as given; validated by the caller).
inline planning::SolveOptions make_options(double time_limit, long long max_expansions,
                                           std::size_t memory_mb, bool preferred,
                                           const std::string& landmarks) {
    planning::SolveOptions o;
    o.limits.time_limit = time_limit;
    o.limits.max_expansions = max_expansions;
    o.limits.memory_limit_mb = memory_mb;
    o.search.use_preferred = preferred;
    try {
        o.landmarks = planning::parse_landmarks(landmarks);
    } catch (const std::invalid_argument& e) {
        throw InputError(std::string("landmarks: ") + e.what());
    }
    return o;
}

/// The time limit of a call that runs several searches as one deadline for all of them (also
/// those waiting for a free thread); 0 (or 1e9 s and more) sets none.
inline void share_deadline(planning::SolveOptions& o, double time_limit) {
    if (time_limit > 0.0 && time_limit < 1e9)
        o.limits.deadline = std::chrono::steady_clock::now() +
                            std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                std::chrono::duration<double>(time_limit));
}

} // namespace actmap::bindings
