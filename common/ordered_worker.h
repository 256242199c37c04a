#pragma once

#include <condition_variable>
#include <deque>
#include <exception>
#include <functional>
#include <mutex>
#include <thread>
#include <utility>

namespace tgrsim {

// Runs tasks in order on a thread of its own (image and video encoding) so they overlap the
// next frame's simulation; at most `capacity` wait. Rethrows a task's error on Push or Finish.
class OrderedWorker {
 public:
  explicit OrderedWorker(size_t capacity = 4) : capacity_(capacity), thread_([this] { Run(); }) {}
  // Without Finish() (an error elsewhere): drops the tasks still waiting, joins the thread.
  ~OrderedWorker() {
    {
      std::lock_guard lock(mutex_);
      tasks_.clear();
      done_ = true;
    }
    changed_.notify_all();
    if (thread_.joinable()) thread_.join();
  }
  OrderedWorker(const OrderedWorker&) = delete;
  OrderedWorker& operator=(const OrderedWorker&) = delete;

  // Queues a task; waits while `capacity` tasks wait already.
  void Push(std::function<void()> task) {
    std::unique_lock lock(mutex_);
    changed_.wait(lock, [&] { return tasks_.size() < capacity_ || error_; });
    if (error_) std::rethrow_exception(error_);
    tasks_.push_back(std::move(task));
    changed_.notify_all();
  }

  // Runs every queued task, stops the thread; rethrows the first task error.
  void Finish() {
    {
      std::lock_guard lock(mutex_);
      done_ = true;
    }
    changed_.notify_all();
    if (thread_.joinable()) thread_.join();
    if (error_) std::rethrow_exception(error_);
  }

 private:
  void Run() {
    for (;;) {
      std::function<void()> task;
      {
        std::unique_lock lock(mutex_);
        changed_.wait(lock, [&] { return !tasks_.empty() || done_; });
        if (tasks_.empty()) return;
        task = std::move(tasks_.front());
        tasks_.pop_front();
      }
      changed_.notify_all();
      try {
        task();
      } catch (...) {
        std::lock_guard lock(mutex_);
        error_ = std::current_exception();
        tasks_.clear();
        done_ = true;
        changed_.notify_all();
        return;
      }
    }
  }
  size_t capacity_;
  std::mutex mutex_;
  std::condition_variable changed_;
  std::deque<std::function<void()>> tasks_;
  bool done_{false};
  std::exception_ptr error_;
  std::thread thread_;  // last: starts once everything it uses exists
};

}  // namespace tgrsim
