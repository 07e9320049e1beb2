#pragma once
/// Jobs handed out to the ranks of an MPI job, with results that do not depend on how many
/// ranks there are (ParadisEO's ParallelApply design: index-addressed packets given to free
/// workers, their results written back by index).
///
/// Rank 0 runs the command and owns everything but the jobs. It opens a *session* of a named
/// *service* on every worker (the setup bytes say what to build: an evaluator for a scenario,
/// a sweep's runs), then runs *batches*: jobs 0 … n−1, handed out in packets of consecutive
/// jobs to whichever rank is free, `depth` packets ahead, so that a worker never waits for
/// rank 0 to notice it finished. Rank 0 computes packets of its own between two looks at its
/// messages; once nothing is left to hand out, it takes back a packet a worker holds but has
/// not started and computes it itself, so that the batch ends as soon as it can. A job's result depends only on its index and the session, never on the rank that
/// ran it, so the caller reduces the results in index order as it would without MPI.
///
/// Faults: a worker's exception comes back with its packet and is thrown on rank 0 once the
/// batch is done (the first in job order, as evolution::parallelBatch does); a worker that
/// sends nothing — neither a result nor a heartbeat, sent every `heartbeatS` while it computes —
/// for `silenceTimeoutS` stops the run with a message naming it, and the job is aborted.
#include <chrono>
#include <cstddef>
#include <deque>
#include <optional>
#include <functional>
#include <map>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "distributed/bytes.hpp"
#include "distributed/cluster.hpp"

namespace gnplab::distributed {

struct FarmOptions {
  int depth = 2;                  ///< packets a worker holds at once
  double heartbeatS = 1.0;        ///< a computing worker says it is alive this often
  double silenceTimeoutS = 120.0; ///< a worker holding jobs that says nothing this long has failed
};

/// A worker that went silent: the job cannot end cleanly and is aborted.
class SilentRank : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Rank 0's side. Made once by the command line for a command run under mpirun.
class Farm {
 public:
  Farm(Cluster& cluster, FarmOptions options = {});
  /// Tells every worker to stop (unless the cluster was abandoned).
  ~Farm();
  Farm(const Farm&) = delete;
  Farm& operator=(const Farm&) = delete;

  int ranks() const { return m_cluster.size(); }
  int workers() const { return m_cluster.size() - 1; }
  const FarmOptions& options() const { return m_options; }

  /// Bytes sent and received, packets handed out, over the farm's life (the note's message figures).
  struct Traffic {
    long batches = 0;
    long packets = 0;     ///< handed out to workers
    long reclaimed = 0;   ///< of those, taken back and computed by rank 0
    long duplicated = 0;  ///< of those, computed by the worker too (it had started)
    long bytesSent = 0;
    long bytesReceived = 0;
    /// What was sent since `before` was read.
    Traffic since(const Traffic& before) const {
      return {batches - before.batches,       packets - before.packets,     reclaimed - before.reclaimed,
              duplicated - before.duplicated, bytesSent - before.bytesSent, bytesReceived - before.bytesReceived};
    }
  };
  const Traffic& traffic() const { return m_traffic; }

  /// One batch of a session: jobs [0, n).
  struct Batch {
    std::size_t n = 0;
    std::size_t packetJobs = 1;  ///< at most this many jobs per packet sent to a worker
    std::size_t localJobs = 1;   ///< jobs per packet rank 0 computes itself; 0: none (it only hands out)
    std::function<void(std::size_t job, ByteWriter&)> encode;          ///< what a worker needs of job i
    std::function<void(std::size_t first, std::size_t count)> local;  ///< compute jobs [first, first + count) here
    std::function<void(std::size_t job, ByteReader&)> decode;          ///< job i's result from a worker
    std::function<std::string(std::size_t job)> describe;              ///< "generation 3, individual 17"
    /// Asked before each packet: true hands out no more (run returns once those out are back).
    std::function<bool()> stopRequested;
  };

  /// A service opened on every worker for as long as it lives.
  class Session {
   public:
    Session(Farm& farm, const std::string& service, const Bytes& setup);
    ~Session();
    Session(const Session&) = delete;
    Session& operator=(const Session&) = delete;
    /// Run every job of the batch; throws the first failed job's error (in job order).
    void run(const Batch& batch);

   private:
    Farm& m_farm;
    std::uint32_t m_id;
  };

 private:
  /// A packet out with a worker.
  struct Held {
    std::uint64_t batch;
    std::size_t first, count;
    bool reclaimed;  ///< rank 0 computed it itself: the answer is not needed
  };
  void post(int to, int tag, ByteWriter& message);
  /// Note a message from a worker, reading a result's header from `in` (its status into
  /// `status`): the packet it answers, if the current batch still needs it.
  std::optional<Held> receive(const Message& m, ByteReader& in, std::uint8_t& status);

  Cluster& m_cluster;
  FarmOptions m_options;
  std::uint32_t m_nextSession = 1;
  std::uint64_t m_nextBatch = 1;
  Traffic m_traffic;
  std::vector<std::deque<Held>> m_held;  ///< per rank, in the order sent (and answered)
  std::vector<std::chrono::steady_clock::time_point> m_lastHeard;  ///< per rank
};

/// What a worker runs for a session: packets of consecutive jobs, each read from `jobs` in
/// order, each result written to `results` in order.
class Service {
 public:
  virtual ~Service() = default;
  virtual void run(std::size_t first, std::size_t count, ByteReader& jobs, ByteWriter& results) = 0;
};
using ServiceMaker = std::function<std::unique_ptr<Service>(ByteReader& setup)>;
using ServiceTable = std::map<std::string, ServiceMaker, std::less<>>;

/// A worker rank's life: open, run and close the services rank 0 asks for, until it says stop.
/// The services are built and run on one computing thread of their own; this (the main)
/// thread only talks to rank 0. Returns the process's exit status.
int serve(Cluster& cluster, const ServiceTable& services, FarmOptions options = {});

/// The farm that evaluators and sweeps made on this thread hand their jobs to; none (nullptr):
/// they compute in-process, as without MPI. The command line sets it for the command it runs
/// under mpirun; a farm's local jobs run with none, so that nothing is farmed out twice.
Farm* currentFarm();
class FarmScope {
 public:
  explicit FarmScope(Farm* farm);
  ~FarmScope();
  FarmScope(const FarmScope&) = delete;
  FarmScope& operator=(const FarmScope&) = delete;

 private:
  Farm* m_previous;
};

}  // namespace gnplab::distributed
