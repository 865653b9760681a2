// Frame files written in the background while the next frames render: a
// bounded queue served by a few writer threads, each with its own FrameWriter
// (its quantiser and buffers reused from frame to frame).
#pragma once

#include <atomic>
#include <condition_variable>
#include <deque>
#include <exception>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

#include "camanim/image/frame_output.hpp"

namespace camanim {

class WriteQueue {
 public:
  // One write: runs on a writer thread with that thread's FrameWriter.
  using Write = std::function<void(FrameWriter& writer)>;

  // `threads` writer threads (started at the first push); at most `capacity`
  // writes queued or running at once (at least `threads`), which bounds the
  // memory of the frames they hold.
  WriteQueue(int threads, int capacity);
  // Waits for the writes in flight (their errors are dropped) and joins the threads.
  ~WriteQueue();
  WriteQueue(const WriteQueue&) = delete;
  WriteQueue& operator=(const WriteQueue&) = delete;

  // Queues `write`, first waiting while the queue is full. The first write
  // that throws stops the queue: the writes not started yet are dropped, and
  // this push (or the next) and finish() rethrow its exception, so a run
  // stops with that one error.
  void push(Write write);
  // Waits until at most `in_flight` writes are queued or running (the newest
  // ones); rethrows the first error. With one writer thread, `settle(1)` after
  // a push means every earlier write is on disk.
  void settle(int in_flight);
  // Rethrows the first error, if a write failed; does not wait. Thread-safe and
  // cheap (one atomic load while nothing failed), for render threads.
  void check();
  // Waits until every queued write is done; rethrows the first error.
  void finish();
  // Waits until every queued write is done, without rethrowing (destructors).
  void wait() noexcept;

  int capacity() const { return capacity_; }

 private:
  void serve();
  void rethrow_error_locked() const;

  const int thread_count_;
  const int capacity_;
  std::mutex mutex_;
  std::condition_variable changed_;  // a write was queued or ended, or the queue stops
  std::deque<Write> queued_;
  int running_ = 0;
  bool stopping_ = false;
  std::exception_ptr error_;  // the first write's exception
  std::atomic<bool> failed_{false};  // error_ is set
  std::vector<std::thread> threads_;
};

}  // namespace camanim
