#pragma once
/// The processes of one MPI job (`mpirun -np N gnplab ...`) and the messages between them.
/// Rank 0 runs the command; the others serve it (distributed/farm.hpp). A process that no MPI
/// launcher started, or a gnplab built without MPI, is a cluster of one and makes no MPI call,
/// so everything works as it does without MPI.
///
/// MPI is initialised with MPI_THREAD_FUNNELED: only the thread that made the Cluster (the
/// process's main thread) sends and receives; OpenMP threads compute.
#include <chrono>
#include <deque>
#include <memory>
#include <optional>

#include "distributed/bytes.hpp"

namespace gnplab::distributed {

struct Message {
  int source = -1;
  int tag = 0;
  Bytes bytes;
};

class Cluster {
 public:
  static constexpr int kAnyTag = -1;

  /// Joins the job the process was started in (MPI_Init_thread), if any.
  Cluster(int& argc, char**& argv);
  /// MPI_Finalize, or MPI_Abort of every rank after abandon().
  ~Cluster();
  Cluster(const Cluster&) = delete;
  Cluster& operator=(const Cluster&) = delete;

  /// Whether this gnplab was built with MPI (GNPLAB_WITH_MPI).
  static bool mpiBuilt();
  int rank() const { return m_rank; }
  int size() const { return m_size; }
  bool isRoot() const { return m_rank == 0; }

  /// Send without waiting for the receiver to take it: the bytes are kept until delivered.
  void post(int to, int tag, Bytes bytes);
  /// Wait until every posted message has been delivered.
  void flush();
  /// A message that has arrived (any rank; any tag, or `tag`), if there is one.
  std::optional<Message> poll(int tag = kAnyTag);
  /// The next message, waiting at most `timeout`: it polls for a moment, then sleeps between
  /// polls, so that a waiting rank leaves its core to one that computes.
  std::optional<Message> wait(std::chrono::duration<double> timeout);
  /// The job cannot end cleanly (a rank has gone silent): the destructor aborts every rank.
  void abandon() { m_abandoned = true; }
  bool abandoned() const { return m_abandoned; }

 private:
  struct Pending;
  void progress();  ///< complete the posted sends that have been delivered

  int m_rank = 0;
  int m_size = 1;
  bool m_initialised = false;  ///< this process called MPI_Init_thread
  bool m_abandoned = false;
  std::deque<std::unique_ptr<Pending>> m_pending;
};

}  // namespace gnplab::distributed
