#include "Parallel/ThreadPool.h"

#include <algorithm>

namespace arm
{

int resolveThreadCount(int requested)
{
  if (requested > 0)
  {
    return requested;
  }
  const unsigned cores = std::thread::hardware_concurrency();
  return cores > 0 ? static_cast<int>(cores) : 1;
}

ThreadPool::ThreadPool(int threads)
{
  const int n = std::max(1, threads);
  this->Workers.reserve(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i)
  {
    this->Workers.emplace_back([this] { this->work(); });
  }
}

ThreadPool::~ThreadPool()
{
  {
    std::lock_guard<std::mutex> lock(this->Mutex);
    this->Stopping = true;
  }
  this->WorkReady.notify_all();
  for (std::thread& t : this->Workers)
  {
    t.join();
  }
}

void ThreadPool::work()
{
  std::size_t seen = 0;
  std::unique_lock<std::mutex> lock(this->Mutex);
  while (true)
  {
    this->WorkReady.wait(lock, [&] { return this->Stopping || this->Batch != seen; });
    if (this->Stopping)
    {
      return;
    }
    seen = this->Batch;
    // Take tasks of this batch until none is left; each index goes to one worker.
    while (this->Next < this->Count)
    {
      const std::size_t i = this->Next++;
      const auto* task = this->Task;
      lock.unlock();
      std::exception_ptr failure;
      try
      {
        (*task)(i);
      }
      catch (...)
      {
        failure = std::current_exception();
      }
      lock.lock();
      if (failure && !this->Failure)
      {
        this->Failure = failure;
      }
      if (++this->Finished == this->Count)
      {
        this->WorkDone.notify_all();
      }
    }
  }
}

void ThreadPool::run(std::size_t count, const std::function<void(std::size_t)>& task,
  const std::function<void()>& poll, std::chrono::milliseconds interval)
{
  if (count == 0)
  {
    return;
  }
  std::unique_lock<std::mutex> lock(this->Mutex);
  this->Task = &task;
  this->Count = count;
  this->Next = 0;
  this->Finished = 0;
  this->Failure = nullptr;
  ++this->Batch;
  this->WorkReady.notify_all();
  while (this->Finished < this->Count)
  {
    this->WorkDone.wait_for(lock, interval, [&] { return this->Finished == this->Count; });
    if (poll && this->Finished < this->Count)
    {
      lock.unlock();
      poll();
      lock.lock();
    }
  }
  this->Task = nullptr;
  std::exception_ptr failure = this->Failure;
  this->Failure = nullptr;
  lock.unlock();
  if (failure)
  {
    std::rethrow_exception(failure);
  }
}

} // namespace arm
