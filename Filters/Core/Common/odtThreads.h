// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file odtThreads.h
 * @brief A small pool of std::threads and a chunked parallel loop whose
 *        results do not depend on the number of threads.
 *
 * Reproducibility is a requirement (the same seed gives the same mesh and
 * history, whatever the thread count), so the work is cut into chunks of a
 * fixed size (never depending on the thread count), threads take chunks in
 * any order, and whatever is combined across chunks is combined afterwards,
 * in chunk order, by the caller: each chunk's results go to their own slots.
 * A pool of one thread (or none) runs the chunks in order on the caller's
 * thread: the same results.
 *
 * std::thread rather than oneTBB: the loops are few and regular (per tet,
 * per face), and fixed chunking is all they need; no new dependency.
 */
#ifndef odtThreads_h
#define odtThreads_h

#include <algorithm>
#include <condition_variable>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace odt
{

class ThreadPool
{
public:
  /// `threads`: 0 for all hardware threads, else that many (the caller's
  /// thread counts as one).
  explicit ThreadPool(int threads = 1);
  ~ThreadPool();
  ThreadPool(const ThreadPool&) = delete;
  ThreadPool& operator=(const ThreadPool&) = delete;

  int GetNumberOfThreads() const { return static_cast<int>(this->Workers.size()) + 1; }

  /// Calls body(chunk) for every chunk in [0, chunks), on all threads; returns
  /// when every call has returned. `body` must not throw.
  void Run(int chunks, const std::function<void(int)>& body);

  /// The number of threads `threads` means (0: all hardware threads).
  static int Resolve(int threads);

private:
  std::vector<std::thread> Workers;
  std::mutex Mutex;
  std::condition_variable Wake, Done;
  const std::function<void(int)>* Body = nullptr;
  int Chunks = 0;
  int Next = 0;
  int Finished = 0;
  unsigned Job = 0;
  bool Stop = false;

  void Work();
  /// Takes and runs chunks until none is left (Mutex held on entry and exit).
  void Drain(std::unique_lock<std::mutex>& lock);
};

/// Calls body(begin, end) on consecutive ranges of `grain` items covering
/// [0, count), chunk c being [c·grain, min((c+1)·grain, count)), on the
/// pool's threads (in order on this thread without a pool).
template <typename F>
void ParallelFor(ThreadPool* pool, int count, int grain, F&& body)
{
  if (count <= 0)
  {
    return;
  }
  const int chunks = (count + grain - 1) / grain;
  const auto chunk = [&](int c) { body(c * grain, std::min(count, (c + 1) * grain)); };
  if (!pool || pool->GetNumberOfThreads() == 1 || chunks == 1)
  {
    for (int c = 0; c < chunks; ++c)
    {
      chunk(c);
    }
    return;
  }
  pool->Run(chunks, chunk);
}

} // namespace odt

#endif
