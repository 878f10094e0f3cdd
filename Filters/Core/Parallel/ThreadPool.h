// A small pool of std::threads for the Core's parallel work (meshing the
// subdomains of a decomposition at the same time).
//
// The Core has no VTK, so it cannot use vtkSMPTools; and ParaView 5.11 on
// Debian runs vtkSMPTools on its Sequential backend unless the environment
// variable VTK_SMP_BACKEND_IN_USE names another one, so even the VTK side
// would get one thread by default. The pool is plain C++17 and needs only
// Threads::Threads at link time.
#pragma once

#include <chrono>
#include <condition_variable>
#include <cstddef>
#include <exception>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace arm
{

/// The number of threads `requested` stands for: itself when positive, all
/// cores (std::thread::hardware_concurrency, at least 1) for 0 or less.
int resolveThreadCount(int requested);

class ThreadPool
{
public:
  /// Starts `threads` workers (at least 1).
  explicit ThreadPool(int threads);
  /// Joins the workers (after the running batch, if any, has finished).
  ~ThreadPool();
  ThreadPool(const ThreadPool&) = delete;
  ThreadPool& operator=(const ThreadPool&) = delete;

  int size() const { return static_cast<int>(this->Workers.size()); }

  /// Runs task(i) for every i in [0, count), each once, on the workers, in the
  /// order of i as workers become free. The calling thread waits and calls
  /// `poll` (when given) about every `interval` until all tasks are done: it
  /// is where progress is reported, since callbacks of the caller (VTK's
  /// UpdateProgress) must not run on a worker. The first exception a task
  /// throws is thrown here once every task has ended.
  void run(std::size_t count, const std::function<void(std::size_t)>& task,
    const std::function<void()>& poll = {},
    std::chrono::milliseconds interval = std::chrono::milliseconds(50));

private:
  void work();

  std::vector<std::thread> Workers;
  std::mutex Mutex;
  std::condition_variable WorkReady;
  std::condition_variable WorkDone;
  const std::function<void(std::size_t)>* Task = nullptr;
  std::size_t Count = 0;
  std::size_t Next = 0;     // the next task index to hand out
  std::size_t Finished = 0; // tasks of the batch that have ended
  std::size_t Batch = 0;    // counts batches, so a worker knows a new one came
  bool Stopping = false;
  std::exception_ptr Failure;
};

} // namespace arm
