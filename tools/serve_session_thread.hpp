// meo serve's session thread (docs/LIMITS.md, "meo serve"): every request that reads or edits the
// session runs on this one thread, one at a time, while httplib's many connection workers only read
// requests and write replies. The session was behind one mutex anyway; running it on one thread also
// keeps its memory in one malloc arena and one stack, so the process's size follows what the session
// keeps (an edit run on whichever of 128 workers left freed memory in many arenas and stacks).
// Included by cmd_serve.cpp only.
#pragma once

#include <condition_variable>
#include <deque>
#include <functional>
#include <future>
#include <mutex>
#include <thread>

namespace meo::cli {

class SessionThread {
 public:
  SessionThread() : thread_([this] { loop(); }) {}
  ~SessionThread() {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      stop_ = true;
    }
    wake_.notify_one();
    thread_.join();
  }
  SessionThread(const SessionThread&) = delete;
  SessionThread& operator=(const SessionThread&) = delete;

  // Runs `job` on the session thread after the jobs before it; returns when it has run. An exception
  // it throws is rethrown here (httplib turns it into a 500).
  void run(std::function<void()> job) {
    std::packaged_task<void()> task(std::move(job));
    std::future<void> done = task.get_future();
    {
      std::lock_guard<std::mutex> lock(mutex_);
      jobs_.push_back(std::move(task));
    }
    wake_.notify_one();
    done.get();
  }

 private:
  void loop() {
    for (;;) {
      std::packaged_task<void()> task;
      {
        std::unique_lock<std::mutex> lock(mutex_);
        wake_.wait(lock, [this] { return stop_ || !jobs_.empty(); });
        if (jobs_.empty()) return;
        task = std::move(jobs_.front());
        jobs_.pop_front();
      }
      task();
    }
  }

  std::mutex mutex_;
  std::condition_variable wake_;
  std::deque<std::packaged_task<void()>> jobs_;
  bool stop_ = false;
  std::thread thread_;  // last: started once the members above exist
};

}  // namespace meo::cli
