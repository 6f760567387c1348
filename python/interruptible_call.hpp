#pragma once
/// \file interruptible_call.hpp
/// A long C++ call (a solve) made from Python so that Ctrl-C stops it with the best result so
/// far. The call runs on a worker thread with the GIL released; the calling thread waits and,
/// every kPollInterval, takes the GIL and runs Python's pending signal handlers
/// (PyErr_CheckSignals: only the main thread gets signals in Python). When a handler raises
/// (KeyboardInterrupt for SIGINT), the flag the solver polls (lp::Options::interrupt,
/// milp::Options::interrupt) is set, the solver stops at its next check with
/// Status::Interrupted, and the exception is kept until the result is in hand. A Python
/// callback run on the worker (Options::on_iteration) that raises stops the solve the same way.
///
/// \code
///   InterruptibleCall call;
///   options.interrupt = &call.flag();
///   lp::Result r = call.run([&] { return lp::solve(model, options); });
///   py::object result = py::cast(resultOf(model, r));
///   if (call.hasPendingError()) call.raisePending(result);  // KeyboardInterrupt, .result set
///   return result;
/// \endcode
/// The worker must not touch Python objects except under py::gil_scoped_acquire.
#include <atomic>
#include <chrono>
#include <functional>
#include <future>
#include <mutex>
#include <optional>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <utility>

#include <pybind11/pybind11.h>

namespace discern::python {

namespace py = pybind11;

class InterruptibleCall {
 public:
  /// Thrown by stopIfAsked() on the worker: a call that cannot be stopped through a flag (the
  /// T searches, the intent pipeline) leaves at its next progress line this way.
  struct Stopped {};

  /// How often the waiting thread looks for signals (a solve that ends sooner returns at once).
  static constexpr std::chrono::milliseconds kPollInterval{20};

  std::atomic<bool>& flag() { return interrupt_; }

  /// On the worker: throws Stopped once the flag is set.
  void stopIfAsked() const {
    if (interrupt_.load(std::memory_order_relaxed)) throw Stopped{};
  }

  /// Keeps the first Python error (of a signal handler or a callback) and sets the flag.
  void keepError(py::error_already_set&& error) {
    {
      const std::lock_guard<std::mutex> lock(mutex_);
      if (!error_) error_.emplace(std::move(error));
    }
    interrupt_.store(true, std::memory_order_relaxed);
  }

  /// Runs work() on a worker thread (see the file comment); returns its result and rethrows
  /// its C++ exception; a work that left by Stopped raises the kept Python exception (without a
  /// result). Call with the GIL held.
  template <class Work>
  std::invoke_result_t<Work&> run(Work& work) {
    if (PyErr_CheckSignals() != 0) throw py::error_already_set();  // a signal before the start
    std::future<std::invoke_result_t<Work&>> done;
    {
      py::gil_scoped_release release;
      done = std::async(std::launch::async, [&work] { return work(); });
      while (done.wait_for(kPollInterval) != std::future_status::ready) {
        if (interrupt_.load(std::memory_order_relaxed)) continue;  // asked already: wait for the end
        py::gil_scoped_acquire gil;
        if (PyErr_CheckSignals() != 0) keepError(py::error_already_set());
      }
    }
    // A signal that came after the last look (or during a call shorter than kPollInterval)
    // still belongs to this call: its exception carries the result.
    if (!interrupt_.load(std::memory_order_relaxed) && PyErr_CheckSignals() != 0) keepError(py::error_already_set());
    try {
      return done.get();
    } catch (const Stopped&) {
      if (hasPendingError()) raisePending(py::none());
      throw std::runtime_error("stopped without a reason");
    }
  }

  bool hasPendingError() const { return error_.has_value(); }

  /// Raises the kept exception with `result` as its attribute `result` (when the exception
  /// takes attributes). Call with the GIL held.
  [[noreturn]] void raisePending(const py::object& result) {
    py::object value = error_->value();
    if (value && PyObject_SetAttrString(value.ptr(), "result", result.ptr()) != 0) PyErr_Clear();
    py::error_already_set error = std::move(*error_);
    error_.reset();
    throw error;
  }

 private:
  std::atomic<bool> interrupt_{false};
  std::mutex mutex_;
  std::optional<py::error_already_set> error_;
};

/// A progress hook for the library calls without an interrupt flag (DetectOptions::progress,
/// OnlineOptions::progress, IntentOptions::progress): it leaves the call by Stopped once a
/// signal handler raised, and hands each line to the Python callable `fn` under the GIL (None:
/// no call). An exception of `fn` stops the call the same way. `fn` and `call` must outlive it.
inline std::function<void(const std::string&)> progressCallback(const py::object& fn, InterruptibleCall& call) {
  const py::object* callable = &fn;
  InterruptibleCall* owner = &call;
  return [callable, owner](const std::string& line) {
    owner->stopIfAsked();
    if (!callable->is_none()) {
      py::gil_scoped_acquire gil;
      try {
        (*callable)(line);
      } catch (py::error_already_set& e) {
        owner->keepError(std::move(e));
      }
    }
    owner->stopIfAsked();
  };
}

}  // namespace discern::python
