#include "camanim/pipeline/write_queue.hpp"

#include <algorithm>

namespace camanim {

WriteQueue::WriteQueue(int threads, int capacity)
    : thread_count_(std::max(threads, 1)), capacity_(std::max(capacity, std::max(threads, 1))) {}

WriteQueue::~WriteQueue() {
  wait();
  {
    const std::lock_guard lock(mutex_);
    stopping_ = true;
  }
  changed_.notify_all();
  for (std::thread& thread : threads_) thread.join();
}

void WriteQueue::rethrow_error_locked() const {
  if (error_) std::rethrow_exception(error_);
}

void WriteQueue::push(Write write) {
  std::unique_lock lock(mutex_);
  rethrow_error_locked();
  if (threads_.empty())
    for (int i = 0; i < thread_count_; ++i) threads_.emplace_back([this] { serve(); });
  changed_.wait(lock, [&] { return error_ || static_cast<int>(queued_.size()) + running_ < capacity_; });
  rethrow_error_locked();
  queued_.push_back(std::move(write));
  lock.unlock();
  changed_.notify_all();
}

void WriteQueue::settle(int in_flight) {
  std::unique_lock lock(mutex_);
  changed_.wait(lock, [&] { return error_ || static_cast<int>(queued_.size()) + running_ <= in_flight; });
  rethrow_error_locked();
}

void WriteQueue::check() {
  if (!failed_.load(std::memory_order_acquire)) return;
  const std::lock_guard lock(mutex_);
  rethrow_error_locked();
}

void WriteQueue::finish() {
  std::unique_lock lock(mutex_);
  changed_.wait(lock, [&] { return queued_.empty() && running_ == 0; });
  rethrow_error_locked();
}

void WriteQueue::wait() noexcept {
  std::unique_lock lock(mutex_);
  changed_.wait(lock, [&] { return queued_.empty() && running_ == 0; });
}

void WriteQueue::serve() {
  FrameWriter writer;
  std::unique_lock lock(mutex_);
  for (;;) {
    changed_.wait(lock, [&] { return stopping_ || !queued_.empty(); });
    if (queued_.empty()) return;  // stopping, nothing left
    Write write = std::move(queued_.front());
    queued_.pop_front();
    ++running_;
    lock.unlock();
    std::exception_ptr failure;
    try {
      write(writer);
    } catch (...) {
      failure = std::current_exception();
    }
    write = nullptr;  // let go of the frame before the queue reports room
    lock.lock();
    --running_;
    if (failure && !error_) {
      error_ = failure;
      failed_.store(true, std::memory_order_release);
      queued_.clear();  // a failed run writes nothing more
    }
    changed_.notify_all();
  }
}

}  // namespace camanim
