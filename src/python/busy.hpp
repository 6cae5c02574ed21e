#pragma once
// One object used by two calls at once (docs/PYTHON.md "Threads"): CatchEnv,
// VecCatchEnv and Flight release the GIL while they fly, and a Python pilot
// runs Python code inside a step, so without a guard a second thread (or the
// pilot itself) could step the same flight at the same time. Every call that
// changes the state claims the object's BusyFlag first, before it reads an
// argument; a call that finds it claimed raises BusyError and touches nothing.
// Claims are made with the GIL held (before it is released), so a read-out,
// which holds the GIL throughout, that finds the flag free cannot be overtaken.
#include <atomic>
#include <stdexcept>
#include <string>
#include <thread>

namespace rmpcatch::python {

/// Python: rmpcatch.BusyError, a RuntimeError.
class BusyError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class BusyFlag {
 public:
  /// `object`: the Python class name the errors use ("CatchEnv", "Flight", ...).
  explicit BusyFlag(const char* object) : object_(object) {}
  BusyFlag(const BusyFlag&) = delete;
  BusyFlag& operator=(const BusyFlag&) = delete;

  /// Claims the object for the call `op` (a method name) or throws BusyError.
  void claim(const char* op) {
    if (busy_.exchange(true, std::memory_order_acq_rel)) throw BusyError(message(op));
    owner_.store(std::this_thread::get_id(), std::memory_order_relaxed);
    op_.store(op, std::memory_order_relaxed);
  }
  void release() {
    op_.store(nullptr, std::memory_order_relaxed);
    owner_.store(std::thread::id(), std::memory_order_relaxed);
    busy_.store(false, std::memory_order_release);
  }
  /// A read-out `what`: refused (BusyError) while a call on another thread is
  /// inside; the thread of that call itself may read (a Python pilot reading
  /// its flight from inside plan()).
  void checkRead(const char* what) const {
    if (busy_.load(std::memory_order_acquire) && owner_.load(std::memory_order_relaxed) != std::this_thread::get_id()) {
      throw BusyError(message(what));
    }
  }

 private:
  std::string message(const char* op) const {
    const char* in = op_.load(std::memory_order_relaxed);
    const std::string inside = in ? std::string(in) : std::string("another call");
    const std::string head = std::string(object_) + "." + op + ": ";
    if (owner_.load(std::memory_order_relaxed) == std::this_thread::get_id()) {
      return head + "the " + object_ + " is in use by its own " + inside +
             " on this thread (called from inside it, e.g. from the pilot's plan())";
    }
    return head + "the " + object_ + " is in use by another thread (" + inside + "); one " + object_ +
           " serves one thread at a time: give each thread its own";
  }

  const char* object_;
  std::atomic<bool> busy_{false};
  std::atomic<std::thread::id> owner_{};
  std::atomic<const char*> op_{nullptr};
};

/// Claims `flag` for the scope of a call.
class BusyGuard {
 public:
  BusyGuard(BusyFlag& flag, const char* op) : flag_(flag) { flag_.claim(op); }
  ~BusyGuard() { flag_.release(); }
  BusyGuard(const BusyGuard&) = delete;
  BusyGuard& operator=(const BusyGuard&) = delete;

 private:
  BusyFlag& flag_;
};

}  // namespace rmpcatch::python
