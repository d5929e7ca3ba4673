// One background thread that runs jobs in the order they were posted: `pitch render`
// draws the next picture while this one is being encoded and written (PNG, video pipe),
// and the files still come out in play order.
#pragma once
#include <condition_variable>
#include <cstddef>
#include <deque>
#include <exception>
#include <functional>
#include <mutex>
#include <thread>

namespace pitch {

class OrderedWorker {
 public:
  /// At most `max_waiting` jobs wait (each holds a picture: this bounds the memory).
  explicit OrderedWorker(std::size_t max_waiting = 2);
  /// Runs what is queued, then stops (a failure is dropped: call finish() to see it).
  ~OrderedWorker();
  OrderedWorker(const OrderedWorker&) = delete;
  OrderedWorker& operator=(const OrderedWorker&) = delete;

  /// Queues `job`, blocking while the queue is full. Rethrows the exception of a job that
  /// failed earlier; the jobs after a failed one are dropped.
  void post(std::function<void()> job);
  /// Waits until every job has run; rethrows the first failure.
  void finish();

 private:
  void run();

  std::size_t max_waiting_;
  std::mutex mutex_;
  std::condition_variable changed_;
  std::deque<std::function<void()>> jobs_;
  bool busy_ = false;
  bool stopping_ = false;
  std::exception_ptr failure_;
  std::thread thread_;  // last: starts after the members it uses
};

}  // namespace pitch
