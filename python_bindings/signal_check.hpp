// A RunMonitor for loops that run without the GIL: at most every 50 ms it takes the GIL for
// a moment to run Python's signal handlers, so that Ctrl-C stops a long run promptly. Poll it
// from the thread that released the GIL only (the KeyboardInterrupt is left set there).
// Python runs signal handlers in the main thread only, so a run on a worker thread (a sweep's
// thread pool) cannot see Ctrl-C: interrupt_runs() (shipbs._core.interrupt_runs, called by the
// main thread when it catches KeyboardInterrupt) stops every run started before it, in every
// thread, at its next poll, with KeyboardInterrupt.
#pragma once

#include <pybind11/pybind11.h>

#include <atomic>
#include <chrono>
#include <cstdint>

#include "shipbs/sim/simulator.hpp"

namespace shipbs_py {

// Counts interrupt_runs() calls; a monitor stops when it differs from its value at construction.
inline std::atomic<std::uint64_t> interrupt_epoch{0};
inline void interrupt_runs() noexcept { interrupt_epoch.fetch_add(1, std::memory_order_relaxed); }

class PythonSignals final : public shipbs::RunMonitor {
public:
    bool keep_going() noexcept override {
        if (interrupt_epoch.load(std::memory_order_relaxed) != epoch_) {
            const PyGILState_STATE gil = PyGILState_Ensure();
            if (!PyErr_Occurred()) PyErr_SetNone(PyExc_KeyboardInterrupt);
            PyGILState_Release(gil);
            return false;
        }
        const auto now = std::chrono::steady_clock::now();
        if (now < next_) return true;
        next_ = now + std::chrono::milliseconds(50);
        const PyGILState_STATE gil = PyGILState_Ensure();
        const bool raised = PyErr_CheckSignals() != 0;  // the exception stays set for the caller
        PyGILState_Release(gil);
        return !raised;
    }

private:
    std::uint64_t epoch_ = interrupt_epoch.load(std::memory_order_relaxed);
    std::chrono::steady_clock::time_point next_ = std::chrono::steady_clock::now();
};

}  // namespace shipbs_py
