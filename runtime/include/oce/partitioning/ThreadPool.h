//===- oce/partitioning/ThreadPool.h - Worker threads -----------*- C++ -*-===//
//
// Thesis §5.2.1, "Concurrent Solution": independent subproblems "could be
// solved as subprocesses spawned on different processors". A fixed set of
// std::threads taking tasks from one queue (a mutex and a condition
// variable: the tasks here are whole subsystem solutions, milliseconds or
// more, so the queue is never the bottleneck):
//
//   oce::ThreadPool pool(2);
//   std::future<double> f = pool.submit([] { return solveSomething(); });
//   double x = f.get();              // rethrows what the task threw
//
// The destructor finishes the queued tasks and joins the workers.
//
//===----------------------------------------------------------------------===//
#ifndef OCE_PARTITIONING_THREADPOOL_H
#define OCE_PARTITIONING_THREADPOOL_H

#include <condition_variable>
#include <exception>
#include <functional>
#include <future>
#include <memory>
#include <mutex>
#include <queue>
#include <string>
#include <thread>
#include <type_traits>
#include <vector>

namespace oce {

class ThreadPool {
public:
  /// \p Threads workers (at least one; an error otherwise).
  explicit ThreadPool(unsigned Threads);
  /// One worker per hardware thread (one if the count is unknown).
  ThreadPool();
  ~ThreadPool();

  ThreadPool(const ThreadPool &) = delete;
  ThreadPool &operator=(const ThreadPool &) = delete;

  unsigned threads() const { return static_cast<unsigned>(Workers.size()); }

  /// Queues \p F; its result, or what it threw, comes through the future.
  template <typename F> auto submit(F Task) -> std::future<decltype(Task())>;

  /// True on one of this pool's workers. A task that waited there for
  /// other tasks of the same pool could wait for ever (every worker
  /// waiting), so nested partitioning runs inline instead (see
  /// IndependentSubsystems).
  bool insideWorker() const;

private:
  void enqueue(std::function<void()> Task);
  void work();

  std::vector<std::thread> Workers;
  std::queue<std::function<void()>> Tasks;
  std::mutex Lock;
  std::condition_variable Wake;
  bool Stopping = false;
};

template <typename F>
auto ThreadPool::submit(F Task) -> std::future<decltype(Task())> {
  using R = decltype(Task());
  // std::function needs a copyable callable; packaged_task is move-only.
  auto P = std::make_shared<std::packaged_task<R()>>(std::move(Task));
  std::future<R> Result = P->get_future();
  enqueue([P] { (*P)(); });
  return Result;
}

/// Runs Job(0), ..., Job(N - 1) on \p Pool's workers, or one after the
/// other on this thread when \p Pool is null or this thread is one of its
/// workers (waiting there for the pool would deadlock). Every job runs to
/// its end whatever the others do; slot I holds what Job(I) threw (null if
/// nothing). Returns after the last job has ended.
std::vector<std::exception_ptr>
runEach(ThreadPool *Pool, std::size_t N,
        const std::function<void(std::size_t)> &Job);

/// What \p E says: its what(), or that it is not a std::exception.
std::string messageOf(const std::exception_ptr &E);

} // namespace oce

#endif // OCE_PARTITIONING_THREADPOOL_H
