#include "drivers/io/worker_thread.hpp"

#include <utility>

namespace lrodom::drivers::io {

WorkerThread::WorkerThread(std::string name) : name_(std::move(name)) {
  if (name_.size() > 15) name_.resize(15);
}

WorkerThread::~WorkerThread() { stop(); }

void WorkerThread::start(std::function<void()> loop) {
  if (thread_.joinable()) return;
  stop_requested_.store(false, std::memory_order_relaxed);
  ended_.store(false, std::memory_order_relaxed);
  thread_ = std::thread([this, loop = std::move(loop)] {
    loop();
    ended_.store(true, std::memory_order_release);
  });
  pthread_setname_np(thread_.native_handle(), name_.c_str());
}

void WorkerThread::stop() {
  if (!thread_.joinable()) return;
  stop_requested_.store(true, std::memory_order_relaxed);
  thread_.join();
}

void WorkerThread::join() {
  if (thread_.joinable()) thread_.join();
}

}  // namespace lrodom::drivers::io
