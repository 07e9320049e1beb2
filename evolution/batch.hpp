#pragma once
/// The batch evaluator's loop: n independent jobs on OpenMP threads. Results never depend on
/// the thread count as long as each job is a pure function of its index (its seeds derive
/// from the index, never from the thread). An exception must not leave the parallel region
/// (std::terminate): each job's is caught, and the first in index order is rethrown
/// afterwards, prefixed with what `describe(i)` says about the job.
#include <omp.h>

#include <cstddef>
#include <stdexcept>
#include <string>
#include <vector>

namespace gnplab::evolution {

/// Worker threads for a request: 0 means OpenMP's default (all cores).
inline int resolveThreads(int requested) { return requested > 0 ? requested : omp_get_max_threads(); }

/// job(i, thread) for i in [0, n), thread in [0, threads).
template <class Job, class Describe>
void parallelBatch(std::size_t n, int threads, Job&& job, Describe&& describe) {
  std::vector<std::string> errors(n);
  const long count = static_cast<long>(n);
#pragma omp parallel for schedule(dynamic, 1) num_threads(threads)
  for (long i = 0; i < count; ++i) {
    try {
      job(static_cast<std::size_t>(i), omp_get_thread_num());
    } catch (const std::exception& e) {
      errors[static_cast<std::size_t>(i)] = e.what();
    }
  }
  for (std::size_t i = 0; i < n; ++i) {
    if (!errors[i].empty()) throw std::runtime_error(describe(i) + ": " + errors[i]);
  }
}

}  // namespace gnplab::evolution
