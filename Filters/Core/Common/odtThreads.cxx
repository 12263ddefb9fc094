// SPDX-License-Identifier: BSD-3-Clause
#include "odtThreads.h"

namespace odt
{

int ThreadPool::Resolve(int threads)
{
  if (threads > 0)
  {
    return threads;
  }
  const unsigned hardware = std::thread::hardware_concurrency();
  return hardware > 0 ? static_cast<int>(hardware) : 1;
}

ThreadPool::ThreadPool(int threads)
{
  const int n = Resolve(threads);
  for (int i = 1; i < n; ++i)
  {
    this->Workers.emplace_back([this]() { this->Work(); });
  }
}

ThreadPool::~ThreadPool()
{
  {
    std::lock_guard<std::mutex> lock(this->Mutex);
    this->Stop = true;
  }
  this->Wake.notify_all();
  for (std::thread& t : this->Workers)
  {
    t.join();
  }
}

void ThreadPool::Drain(std::unique_lock<std::mutex>& lock)
{
  while (this->Next < this->Chunks)
  {
    const int c = this->Next++;
    const std::function<void(int)>& body = *this->Body;
    lock.unlock();
    body(c);
    lock.lock();
    if (++this->Finished == this->Chunks)
    {
      this->Done.notify_all();
    }
  }
}

void ThreadPool::Work()
{
  std::unique_lock<std::mutex> lock(this->Mutex);
  unsigned seen = 0;
  while (true)
  {
    this->Wake.wait(lock, [&]() { return this->Stop || this->Job != seen; });
    if (this->Stop)
    {
      return;
    }
    seen = this->Job;
    this->Drain(lock);
  }
}

void ThreadPool::Run(int chunks, const std::function<void(int)>& body)
{
  std::unique_lock<std::mutex> lock(this->Mutex);
  this->Body = &body;
  this->Chunks = chunks;
  this->Next = 0;
  this->Finished = 0;
  ++this->Job;
  this->Wake.notify_all();
  this->Drain(lock);
  this->Done.wait(lock, [&]() { return this->Finished == this->Chunks; });
  this->Body = nullptr;
  this->Chunks = 0;
}

} // namespace odt
