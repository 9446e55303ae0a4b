//===- ThreadPool.cpp - Workers for concurrent solution -------------------===//

#include "oce/partitioning/ThreadPool.h"
#include "oce/core/Error.h"

#include <algorithm>
#include <string>

namespace oce {

namespace {
/// The pool whose worker this thread is (none on other threads).
thread_local const ThreadPool *CurrentPool = nullptr;
} // namespace

ThreadPool::ThreadPool(unsigned Threads) {
  if (Threads == 0)
    throw Error("ThreadPool: at least one thread, not 0");
  Workers.reserve(Threads);
  for (unsigned I = 0; I < Threads; ++I)
    Workers.emplace_back([this] { work(); });
}

ThreadPool::ThreadPool()
    : ThreadPool(std::max(1u, std::thread::hardware_concurrency())) {}

ThreadPool::~ThreadPool() {
  {
    std::lock_guard<std::mutex> G(Lock);
    Stopping = true;
  }
  Wake.notify_all();
  for (std::thread &W : Workers)
    W.join();
}

bool ThreadPool::insideWorker() const { return CurrentPool == this; }

void ThreadPool::enqueue(std::function<void()> Task) {
  {
    std::lock_guard<std::mutex> G(Lock);
    if (Stopping)
      throw Error("ThreadPool: a task submitted while the pool shuts down");
    Tasks.push(std::move(Task));
  }
  Wake.notify_one();
}

void ThreadPool::work() {
  CurrentPool = this;
  for (;;) {
    std::function<void()> Task;
    {
      std::unique_lock<std::mutex> G(Lock);
      Wake.wait(G, [this] { return Stopping || !Tasks.empty(); });
      if (Tasks.empty())
        return; // stopping, and nothing left to do
      Task = std::move(Tasks.front());
      Tasks.pop();
    }
    Task(); // a packaged_task: what it throws goes to its future
  }
}

std::vector<std::exception_ptr>
runEach(ThreadPool *Pool, std::size_t N,
        const std::function<void(std::size_t)> &Job) {
  std::vector<std::exception_ptr> Thrown(N);
  if (!Pool || Pool->insideWorker()) {
    for (std::size_t I = 0; I < N; ++I) {
      try {
        Job(I);
      } catch (...) {
        Thrown[I] = std::current_exception();
      }
    }
    return Thrown;
  }
  std::vector<std::future<void>> Done;
  Done.reserve(N);
  try {
    for (std::size_t I = 0; I < N; ++I)
      Done.push_back(Pool->submit([&Job, I] { Job(I); }));
  } catch (...) {
    for (std::future<void> &F : Done) // they use the caller's frame
      F.wait();
    throw;
  }
  for (std::size_t I = 0; I < N; ++I) {
    try {
      Done[I].get();
    } catch (...) {
      Thrown[I] = std::current_exception();
    }
  }
  return Thrown;
}

std::string messageOf(const std::exception_ptr &E) {
  try {
    std::rethrow_exception(E);
  } catch (const std::exception &X) {
    return X.what();
  } catch (...) {
    return "an exception that is not a std::exception";
  }
}

} // namespace oce
