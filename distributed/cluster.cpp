#include "distributed/cluster.hpp"

#include <cstdlib>
#include <stdexcept>
#include <string>
#include <thread>

#if GNPLAB_WITH_MPI
// The C API only (MPI's C++ bindings are deprecated): CMake's MPI_CXX_SKIP_MPICXX defines the
// macros that leave them out.
#include <mpi.h>
#endif

namespace gnplab::distributed {

namespace {

/// Whether an MPI launcher started this process: Open MPI's mpirun, or a PMI one (MPICH's
/// hydra, Slurm's srun). Without one, MPI_Init would make a singleton job: no use, and slower.
bool launchedByMpi() {
  for (const char* name : {"OMPI_COMM_WORLD_SIZE", "PMIX_RANK", "PMI_SIZE"}) {
    if (std::getenv(name) != nullptr) return true;
  }
  return false;
}

}  // namespace

#if GNPLAB_WITH_MPI

struct Cluster::Pending {
  MPI_Request request = MPI_REQUEST_NULL;
  Bytes bytes;
};

bool Cluster::mpiBuilt() { return true; }

Cluster::Cluster(int& argc, char**& argv) {
  if (!launchedByMpi()) return;
  // Open MPI's memory patcher hooks every allocation and release of the process (for the
  // registration caches of RDMA networks): it made the main job 9 % slower, on one rank and on
  // two (docs/results.md, MPI). Off unless the user sets it (an InfiniBand cluster may want it).
  ::setenv("OMPI_MCA_memory", "^patcher", 0);
  int provided = 0;
  if (MPI_Init_thread(&argc, &argv, MPI_THREAD_FUNNELED, &provided) != MPI_SUCCESS) {
    throw std::runtime_error("MPI_Init_thread failed");
  }
  m_initialised = true;
  if (provided < MPI_THREAD_FUNNELED) {
    MPI_Finalize();
    throw std::runtime_error("this MPI cannot serve a process with threads (MPI_THREAD_FUNNELED)");
  }
  MPI_Comm_rank(MPI_COMM_WORLD, &m_rank);
  MPI_Comm_size(MPI_COMM_WORLD, &m_size);
}

Cluster::~Cluster() {
  if (!m_initialised) return;
  if (m_abandoned) MPI_Abort(MPI_COMM_WORLD, 1);
  flush();
  MPI_Finalize();
}

void Cluster::post(int to, int tag, Bytes bytes) {
  if (to < 0 || to >= m_size || to == m_rank) throw std::logic_error("a message to rank " + std::to_string(to));
  auto p = std::make_unique<Pending>();
  p->bytes = std::move(bytes);
  MPI_Isend(p->bytes.data(), static_cast<int>(p->bytes.size()), MPI_BYTE, to, tag, MPI_COMM_WORLD, &p->request);
  m_pending.push_back(std::move(p));
  progress();
}

void Cluster::flush() {
  for (auto& p : m_pending) MPI_Wait(&p->request, MPI_STATUS_IGNORE);
  m_pending.clear();
}

void Cluster::progress() {
  for (auto it = m_pending.begin(); it != m_pending.end();) {
    int done = 0;
    MPI_Test(&(*it)->request, &done, MPI_STATUS_IGNORE);
    it = done ? m_pending.erase(it) : std::next(it);
  }
}

std::optional<Message> Cluster::poll(int tag) {
  if (m_size == 1) return std::nullopt;
  progress();
  int flag = 0;
  MPI_Status status;
  MPI_Iprobe(MPI_ANY_SOURCE, tag == kAnyTag ? MPI_ANY_TAG : tag, MPI_COMM_WORLD, &flag, &status);
  if (!flag) return std::nullopt;
  int count = 0;
  MPI_Get_count(&status, MPI_BYTE, &count);
  Message m{status.MPI_SOURCE, status.MPI_TAG, Bytes(static_cast<std::size_t>(count))};
  MPI_Recv(m.bytes.data(), count, MPI_BYTE, status.MPI_SOURCE, status.MPI_TAG, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
  return m;
}

#else

struct Cluster::Pending {};

bool Cluster::mpiBuilt() { return false; }

Cluster::Cluster(int&, char**&) {
  if (launchedByMpi()) {
    // Started by mpirun, but without MPI every rank would run the whole command on its own.
    throw std::runtime_error("this gnplab was built without MPI (install libopenmpi-dev and rebuild); run it without mpirun");
  }
}
Cluster::~Cluster() = default;
void Cluster::post(int, int, Bytes) { throw std::logic_error("a message in a cluster of one process"); }
void Cluster::progress() {}
void Cluster::flush() {}
std::optional<Message> Cluster::poll(int) { return std::nullopt; }

#endif

std::optional<Message> Cluster::wait(std::chrono::duration<double> timeout) {
  using Clock = std::chrono::steady_clock;
  const auto start = Clock::now();
  // A rank waiting for another's answer spins (its own core has nothing else to do; a generation's
  // batches follow each other within milliseconds), then sleeps, doubling the nap up to 0.5 ms
  // (at most that much latency, once idle).
  constexpr auto kSpin = std::chrono::milliseconds(5);
  auto nap = std::chrono::microseconds(50);
  while (true) {
    if (auto m = poll()) return m;
    const auto waited = Clock::now() - start;
    if (waited >= timeout) return std::nullopt;
    if (waited < kSpin) {
      std::this_thread::yield();  // free when the core is ours; the core's other rank's, oversubscribed
      continue;
    }
    std::this_thread::sleep_for(nap);
    nap = std::min(nap * 2, std::chrono::microseconds(500));
  }
}

}  // namespace gnplab::distributed
