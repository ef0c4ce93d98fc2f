/// \file ChunkedParallel.h
/// \brief Deterministic chunked parallel loop over [0, n) with std::thread.
///
/// The range is cut into fixed chunks whose bounds depend only on n and the chunk size, never on
/// the thread count; each chunk is processed by exactly one thread, and the body must write only
/// to per-item outputs. Results are therefore bit-identical for any thread count. The observer is
/// called from the calling thread only (it takes chunks too and polls between them), so observers
/// need not be thread-safe. On abort the workers stop after their current chunk and
/// AbortedError{stage} is thrown; an exception from the body is rethrown in the caller.
#pragma once

#include "common/Progress.h"

#include <algorithm>
#include <atomic>
#include <cstddef>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

namespace metricalign
{

/// Progress of one parallel stage: reported as begin + (end - begin) * fraction done.
struct ChunkedStage
{
  ProgressObserver& observer;
  double begin;
  double end;
  const char* name;
};

/// Calls body(first, last) for every chunk [first, last) of [0, n).
template <class Body>
void parallelChunks(std::size_t n, std::size_t chunkSize, int threads, const ChunkedStage& stage, Body body)
{
  const std::size_t chunk = std::max<std::size_t>(1, chunkSize);
  const std::size_t numChunks = (n + chunk - 1) / chunk;
  std::atomic<std::size_t> next{ 0 };
  std::atomic<std::size_t> done{ 0 };
  std::atomic<bool> stop{ false };
  std::exception_ptr failure;
  std::mutex failureMutex;
  const auto work = [&](bool caller) {
    while (!stop.load(std::memory_order_relaxed))
    {
      if (caller)
      {
        if (stage.observer.shouldAbort())
        {
          stop = true;
          break;
        }
        stage.observer.progress(stage.begin + (stage.end - stage.begin) *
            static_cast<double>(done.load()) / static_cast<double>(std::max<std::size_t>(1, numChunks)),
          stage.name);
      }
      const std::size_t c = next.fetch_add(1);
      if (c >= numChunks)
      {
        break;
      }
      try
      {
        body(c * chunk, std::min(n, (c + 1) * chunk));
      }
      catch (...)
      {
        const std::lock_guard<std::mutex> lock(failureMutex);
        if (!failure)
        {
          failure = std::current_exception();
        }
        stop = true;
      }
      ++done;
    }
  };
  const std::size_t numThreads =
    std::min<std::size_t>(static_cast<std::size_t>(std::max(1, threads)), std::max<std::size_t>(1, numChunks));
  std::vector<std::thread> workers;
  workers.reserve(numThreads - 1);
  for (std::size_t t = 1; t < numThreads; ++t)
  {
    workers.emplace_back(work, false);
  }
  work(true);
  for (auto& w : workers)
  {
    w.join();
  }
  if (failure)
  {
    std::rethrow_exception(failure);
  }
  if (stop)
  {
    throw AbortedError{ stage.name };
  }
  stage.observer.progress(stage.end, stage.name);
}

} // namespace metricalign
