#include "distributed/farm.hpp"

#include <algorithm>
#include <condition_variable>
#include <deque>
#include <exception>
#include <mutex>
#include <set>
#include <thread>

namespace gnplab::distributed {

namespace {

// Rank 0 → worker.
constexpr int kOpen = 1;    ///< session id, service name, setup bytes
constexpr int kClose = 2;   ///< session id
constexpr int kPacket = 3;  ///< session id, batch, first job, count, the jobs
constexpr int kStop = 4;
constexpr int kCancel = 5;  ///< batch, first job: rank 0 computes that packet itself, if it has not started
// Worker → rank 0.
constexpr int kResult = 11;     ///< batch, first job, count, status, then the results or the error
constexpr int kHeartbeat = 12;  ///< still computing
// A result's status.
constexpr std::uint8_t kFailed = 0, kDone = 1, kCancelled = 2;

using Clock = std::chrono::steady_clock;

thread_local Farm* t_currentFarm = nullptr;

double seconds(Clock::duration d) { return std::chrono::duration<double>(d).count(); }

}  // namespace

Farm* currentFarm() { return t_currentFarm; }
FarmScope::FarmScope(Farm* farm) : m_previous(t_currentFarm) { t_currentFarm = farm; }
FarmScope::~FarmScope() { t_currentFarm = m_previous; }

Farm::Farm(Cluster& cluster, FarmOptions options)
    : m_cluster(cluster),
      m_options(options),
      m_held(static_cast<std::size_t>(cluster.size())),
      m_lastHeard(static_cast<std::size_t>(cluster.size()), Clock::now()) {
  if (!cluster.isRoot()) throw std::logic_error("a farm is rank 0's");
}

Farm::~Farm() {
  if (m_cluster.abandoned()) return;
  // Take the answers still out (reclaimed packets a worker had started, or those of a batch that
  // failed): a worker must not be left sending one. A worker that stays silent that long has failed.
  // The job cannot end cleanly otherwise: abandon() aborts every rank.
  const auto silent = [&](std::size_t r) { return !m_held[r].empty() && seconds(Clock::now() - m_lastHeard[r]) > m_options.silenceTimeoutS; };
  try {
    while (std::any_of(m_held.begin(), m_held.end(), [](const auto& h) { return !h.empty(); })) {
      if (auto m = m_cluster.wait(std::chrono::milliseconds(100))) {
        ByteReader in(m->bytes);
        std::uint8_t status = kFailed;
        receive(*m, in, status);
      }
      for (std::size_t r = 1; r < m_held.size(); ++r) {
        if (silent(r)) {
          m_cluster.abandon();
          return;
        }
      }
    }
  } catch (const std::exception&) {  // an answer that makes no sense
    m_cluster.abandon();
    return;
  }
  for (int r = 1; r < m_cluster.size(); ++r) m_cluster.post(r, kStop, {});
}

std::optional<Farm::Held> Farm::receive(const Message& m, ByteReader& in, std::uint8_t& status) {
  const auto r = static_cast<std::size_t>(m.source);
  if (m.source < 1 || m.source >= ranks()) throw std::logic_error("a message from rank " + std::to_string(m.source));
  m_lastHeard[r] = Clock::now();
  m_traffic.bytesReceived += static_cast<long>(m.bytes.size());
  if (m.tag == kHeartbeat) return std::nullopt;
  if (m.tag != kResult) throw std::logic_error("rank " + std::to_string(m.source) + " sent tag " + std::to_string(m.tag));
  const auto batch = in.get<std::uint64_t>();
  const auto first = in.get<std::uint64_t>();
  const auto count = in.get<std::uint64_t>();
  status = in.get<std::uint8_t>();
  std::deque<Held>& h = m_held[r];
  if (h.empty() || h.front().batch != batch || h.front().first != first || h.front().count != count) {
    throw std::logic_error("rank " + std::to_string(m.source) + " answered jobs it was not given");
  }
  const Held answered = h.front();
  h.pop_front();
  if (answered.reclaimed && status != kCancelled) ++m_traffic.duplicated;
  // Of an earlier batch (reclaimed, or left out when that batch failed): not wanted any more.
  if (answered.batch != m_nextBatch - 1) return std::nullopt;
  return answered;
}

void Farm::post(int to, int tag, ByteWriter& message) {
  m_traffic.bytesSent += static_cast<long>(message.bytes().size());
  m_cluster.post(to, tag, message.take());
}

Farm::Session::Session(Farm& farm, const std::string& service, const Bytes& setup) : m_farm(farm), m_id(farm.m_nextSession++) {
  for (int r = 1; r < farm.ranks(); ++r) {
    ByteWriter w;
    w.put(m_id);
    w.putString(service);
    w.putVector(setup);
    farm.post(r, kOpen, w);
  }
  // Delivered now, while the workers wait for it: rank 0 may next compute for minutes without
  // a call into MPI, and a setup too large to be sent eagerly would wait for it.
  farm.m_cluster.flush();
}

Farm::Session::~Session() {
  if (m_farm.m_cluster.abandoned()) return;
  for (int r = 1; r < m_farm.ranks(); ++r) {
    ByteWriter w;
    w.put(m_id);
    m_farm.post(r, kClose, w);
  }
}

void Farm::Session::run(const Batch& b) {
  const int ranks = m_farm.ranks();
  if (b.localJobs == 0 && ranks < 2) throw std::logic_error("a batch that only rank 0 could compute, which computes none");
  Cluster& cluster = m_farm.m_cluster;
  const FarmOptions& options = m_farm.m_options;
  const std::uint64_t batchId = m_farm.m_nextBatch++;
  ++m_farm.m_traffic.batches;
  std::vector<std::deque<Held>>& held = m_farm.m_held;  // may still hold reclaimed packets of earlier batches
  std::vector<Clock::time_point>& lastHeard = m_farm.m_lastHeard;
  std::vector<std::pair<std::size_t, std::string>> errors;  // (first job, message)
  std::size_t next = 0, remaining = b.n;

  const auto stopping = [&] {
    if (next < b.n && b.stopRequested && b.stopRequested()) {
      remaining -= b.n - next;  // never handed out
      next = b.n;
    }
    return next >= b.n;
  };
  const auto computeHere = [&](std::size_t first, std::size_t count) {
    try {
      b.local(first, count);
    } catch (const std::exception& e) {
      errors.emplace_back(first, e.what());
    }
    remaining -= count;
  };
  // Packets of up to packetJobs, smaller when there are too few jobs for every worker to hold `depth`.
  const std::size_t packetJobs =
      std::clamp<std::size_t>(b.n / static_cast<std::size_t>(ranks * std::max(1, options.depth)), 1, std::max<std::size_t>(1, b.packetJobs));
  const auto sendNext = [&](int r) {
    if (stopping()) return;
    const std::size_t count = std::min(packetJobs, b.n - next);
    ByteWriter w;
    w.put(m_id);
    w.put(batchId);
    w.put<std::uint64_t>(next);
    w.put<std::uint64_t>(count);
    for (std::size_t i = next; i < next + count; ++i) b.encode(i, w);
    if (held[static_cast<std::size_t>(r)].empty()) lastHeard[static_cast<std::size_t>(r)] = Clock::now();
    held[static_cast<std::size_t>(r)].push_back({batchId, next, count, false});
    next += count;
    ++m_farm.m_traffic.packets;
    m_farm.post(r, kPacket, w);
  };
  const auto handle = [&](const Message& m) {
    ByteReader in(m.bytes);
    std::uint8_t status = kFailed;
    const std::optional<Held> answered = m_farm.receive(m, in, status);
    if (!answered) return;
    const std::size_t first = answered->first, count = answered->count;
    if (!answered->reclaimed) {
      if (status == kDone) {
        for (std::size_t i = first; i < first + count; ++i) b.decode(i, in);
        if (!in.atEnd()) throw std::logic_error("rank " + std::to_string(m.source) + "'s answer is longer than its jobs' results");
      } else {
        errors.emplace_back(first, "rank " + std::to_string(m.source) + " (" + b.describe(first) +
                                       (count > 1 ? " and the " + std::to_string(count - 1) + " after it" : "") +
                                       "): " + (status == kFailed ? in.getString() : "cancelled"));
      }
      remaining -= count;
    }
    sendNext(m.source);
  };
  // Nothing left to hand out: rather than wait for a packet a worker has not started (the second
  // it holds), compute it here and tell the worker to skip it. Its result, if it started first, is
  // the same (a job depends on its index only) and is dropped.
  const auto reclaim = [&] {
    for (int r = 1; r < ranks; ++r) {
      auto& h = held[static_cast<std::size_t>(r)];
      const auto ofThisBatch = std::count_if(h.begin(), h.end(), [&](const Held& p) { return p.batch == batchId; });
      if (ofThisBatch < 2 || h.back().reclaimed) continue;  // the first of this batch it holds is being computed
      h.back().reclaimed = true;
      ++m_farm.m_traffic.reclaimed;
      ByteWriter w;
      w.put(batchId);
      w.put<std::uint64_t>(h.back().first);
      m_farm.post(r, kCancel, w);
      computeHere(h.back().first, h.back().count);
      return true;
    }
    return false;
  };
  const auto checkSilence = [&] {
    const auto now = Clock::now();
    for (int r = 1; r < ranks; ++r) {
      const auto& h = held[static_cast<std::size_t>(r)];
      const double silent = seconds(now - lastHeard[static_cast<std::size_t>(r)]);
      if (h.empty() || silent <= options.silenceTimeoutS) continue;
      cluster.abandon();
      const std::string what = h.front().batch == batchId ? b.describe(h.front().first) : "a packet of an earlier batch";
      throw SilentRank("rank " + std::to_string(r) + " has sent nothing for " + std::to_string(static_cast<long>(silent)) +
                       " s while holding " + what + (h.front().count > 1 ? " and the jobs after it" : "") +
                       " (stopped, hanging, or on an unreachable node?); the MPI job is aborted, the last checkpoint is kept");
    }
  };

  for (int d = 0; d < options.depth; ++d) {
    for (int r = 1; r < ranks; ++r) sendNext(r);
  }
  while (remaining > 0) {
    while (auto m = cluster.poll()) handle(*m);
    checkSilence();
    if (b.localJobs > 0 && !stopping()) {
      const std::size_t first = next, count = std::min(b.localJobs, b.n - next);
      next += count;
      computeHere(first, count);
      continue;
    }
    stopping();  // a stop asked while rank 0 hands out only
    if (remaining == 0 || (b.localJobs > 0 && reclaim())) continue;
    if (auto m = cluster.wait(std::chrono::duration<double>(std::min(1.0, options.silenceTimeoutS)))) handle(*m);
  }
  // A reclaimed packet a worker had started is still being answered: a later batch (or the
  // farm's end) drops the answer, rather than this batch waiting for a result it has.
  if (errors.empty()) return;
  std::sort(errors.begin(), errors.end());
  throw std::runtime_error(errors.front().second);
}

namespace {

/// The worker's computing thread: it builds and runs the services, one task at a time, so that
/// their OpenMP teams and workspaces stay on one thread while the main thread talks to rank 0.
class ComputeThread {
 public:
  ComputeThread() : m_thread([this] { loop(); }) {}
  ~ComputeThread() {
    {
      std::lock_guard lock(m_mutex);
      m_quit = true;
    }
    m_wake.notify_all();
    m_thread.join();
  }
  /// Run `task` there.
  void start(std::function<void()> task) {
    {
      std::lock_guard lock(m_mutex);
      m_task = std::move(task);
      m_done = false;
    }
    m_wake.notify_all();
  }
  /// True once the task has finished, false if `timeout` passed first.
  bool waitFor(std::chrono::duration<double> timeout) {
    std::unique_lock lock(m_mutex);
    return m_finished.wait_for(lock, timeout, [this] { return m_done; });
  }

 private:
  void loop() {
    while (true) {
      std::function<void()> task;
      {
        std::unique_lock lock(m_mutex);
        m_wake.wait(lock, [this] { return m_quit || m_task; });
        if (m_quit) return;
        task = std::move(m_task);
        m_task = nullptr;
      }
      task();  // catches its own exceptions
      {
        std::lock_guard lock(m_mutex);
        m_done = true;
      }
      m_finished.notify_all();
    }
  }

  std::mutex m_mutex;
  std::condition_variable m_wake, m_finished;
  std::function<void()> m_task;
  bool m_done = true, m_quit = false;
  std::thread m_thread;  // last: started once the rest exists
};

struct WorkerSession {
  std::unique_ptr<Service> service;
  std::string error;  ///< why it could not be opened
};

}  // namespace

int serve(Cluster& cluster, const ServiceTable& services, FarmOptions options) {
  ComputeThread compute;
  std::map<std::uint32_t, WorkerSession> sessions;
  std::set<std::pair<std::uint64_t, std::uint64_t>> cancelled;  // (batch, first job) rank 0 computes itself
  const auto noteCancel = [&](const Message& m) {
    ByteReader in(m.bytes);
    const auto batch = in.get<std::uint64_t>();
    cancelled.emplace(batch, in.get<std::uint64_t>());
  };
  const auto runThere = [&](std::function<void()> task) {
    compute.start(std::move(task));
    while (!compute.waitFor(std::chrono::duration<double>(options.heartbeatS))) cluster.post(0, kHeartbeat, {});
  };
  const std::string rankName = "rank " + std::to_string(cluster.rank());
  while (true) {
    std::optional<Message> m = cluster.wait(std::chrono::hours(24));
    if (!m) continue;
    ByteReader in(m->bytes);
    switch (m->tag) {
      case kStop: return 0;
      case kCancel: break;  // for a packet already answered (its packet came first): stale
      case kOpen: {
        const auto id = in.get<std::uint32_t>();
        const std::string name = in.getString();
        const Bytes setup = in.getVector<std::byte>();
        WorkerSession& s = sessions[id];
        const auto found = services.find(name);
        if (found == services.end()) {
          s.error = "no service '" + name + "' (rank 0 runs another gnplab build?)";
          break;
        }
        runThere([&] {
          try {
            ByteReader setupReader(setup);
            s.service = found->second(setupReader);
          } catch (const std::exception& e) {
            s.error = "cannot set up " + name + ": " + e.what();
          }
        });
        break;
      }
      case kClose: {
        const auto id = in.get<std::uint32_t>();
        runThere([&] { sessions.erase(id); });  // its workspaces are freed on the thread that made them
        break;
      }
      case kPacket: {
        const auto id = in.get<std::uint32_t>();
        const auto batch = in.get<std::uint64_t>();
        const auto first = in.get<std::uint64_t>();
        const auto count = in.get<std::uint64_t>();
        ByteWriter out;
        out.put(batch);
        out.put(first);
        out.put(count);
        while (auto c = cluster.poll(kCancel)) noteCancel(*c);
        std::erase_if(cancelled, [&](const auto& c) { return c.first < batch; });
        if (cancelled.erase({batch, first}) > 0) {
          out.put(kCancelled);
          cluster.post(0, kResult, out.take());
          break;
        }
        const auto s = sessions.find(id);
        std::string error = s == sessions.end() ? "a packet for a session never opened" : s->second.error;
        if (error.empty()) {
          out.put(kDone);
          runThere([&] {
            try {
              s->second.service->run(first, count, in, out);
              if (!in.atEnd()) throw std::logic_error("a packet longer than its jobs (rank 0 runs another gnplab build?)");
            } catch (const std::exception& e) {
              error = e.what();
            }
          });
        }
        if (!error.empty()) {
          out.clear();
          out.put(batch);
          out.put(first);
          out.put(count);
          out.put(kFailed);
          out.putString(error);
        }
        cluster.post(0, kResult, out.take());
        break;
      }
      default: throw std::logic_error(rankName + ": a message with tag " + std::to_string(m->tag) + " from rank 0");
    }
  }
}

}  // namespace gnplab::distributed
