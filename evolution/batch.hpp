#pragma once
/// The batch evaluator's loop: n independent jobs on OpenMP threads. Results never depend on
/// the thread count as long as each job is a pure function of its index (its seeds derive
/// from the index, never from the thread). An exception must not leave the parallel region
/// (std::terminate): each job's is caught, and the first in index order is rethrown
/// afterwards, prefixed with what `describe(i)` says about the job.
#include <omp.h>

#include <algorithm>
#include <cstddef>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace gnplab::evolution {

/// Worker threads for a request: 0 means OpenMP's default (all cores).
inline int resolveThreads(int requested) { return requested > 0 ? requested : omp_get_max_threads(); }

/// job(i, thread) for i in [0, n), thread in [0, threads).
/// Allocates nothing unless a job fails (hill climbing runs a batch per connection).
template <class Job, class Describe>
void parallelBatch(std::size_t n, int threads, Job&& job, Describe&& describe) {
  std::vector<std::pair<std::size_t, std::string>> errors;  // (job, message), only when one fails
  const long count = static_cast<long>(n);
#pragma omp parallel for schedule(dynamic, 1) num_threads(threads)
  for (long i = 0; i < count; ++i) {
    try {
      job(static_cast<std::size_t>(i), omp_get_thread_num());
    } catch (const std::exception& e) {
#pragma omp critical(gnplab_batch_errors)
      errors.emplace_back(static_cast<std::size_t>(i), e.what());
    }
  }
  if (errors.empty()) return;
  const auto first = std::min_element(errors.begin(), errors.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  throw std::runtime_error(describe(first->first) + ": " + first->second);
}

}  // namespace gnplab::evolution
