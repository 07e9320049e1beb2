// The farm's own cost under mpirun (docs/results.md, MPI): the round trip of a batch of one job
// that does nothing but send its bytes back, for several sizes, and the cost per job of a long
// batch of such jobs handed out in packets. Prints; asserts nothing.
//
//   mpirun -np 2 build/gnplab_mpi_bench
#include <chrono>
#include <cstdio>
#include <memory>

#include "distributed/farm.hpp"

namespace {

using namespace gnplab::distributed;

/// Sends every job's bytes back.
class Echo : public Service {
 public:
  void run(std::size_t, std::size_t count, ByteReader& jobs, ByteWriter& results) override {
    for (std::size_t k = 0; k < count; ++k) {
      jobs.getVector(m_bytes);
      results.putVector(m_bytes);
    }
  }

 private:
  std::vector<std::byte> m_bytes;
};

double seconds(std::chrono::steady_clock::duration d) { return std::chrono::duration<double>(d).count(); }

}  // namespace

int main(int argc, char** argv) {
  Cluster cluster(argc, argv);
  if (cluster.size() < 2) {
    std::fprintf(stderr, "gnplab_mpi_bench: run it under mpirun with 2 ranks or more\n");
    return 2;
  }
  if (!cluster.isRoot()) return serve(cluster, {{"echo", [](ByteReader&) { return std::make_unique<Echo>(); }}});
  Farm farm(cluster);
  Farm::Session session(farm, "echo", {});
  Bytes payload;
  Farm::Batch batch;
  batch.encode = [&](std::size_t, ByteWriter& w) { w.putVector(payload); };
  batch.decode = [&](std::size_t, ByteReader& r) { r.getVector(payload); };
  batch.localJobs = 0;  // rank 0 computes nothing: every job goes out
  batch.describe = [](std::size_t i) { return "job " + std::to_string(i); };
  std::printf("ranks %d\nround trip of a batch of 1 job (rank 0 -> rank 1 -> rank 0):\n", cluster.size());
  for (std::size_t size : {16, 1024, 16384, 262144}) {
    payload.assign(size, std::byte{1});
    batch.n = 1;
    constexpr int kRepeats = 2000;
    for (int i = 0; i < 100; ++i) session.run(batch);  // warm up
    const auto t0 = std::chrono::steady_clock::now();
    for (int i = 0; i < kRepeats; ++i) session.run(batch);
    std::printf("  %7zu bytes: %8.2f us\n", size, seconds(std::chrono::steady_clock::now() - t0) / kRepeats * 1e6);
  }
  std::printf("a batch of 20000 jobs of 1 KB, all answered by the workers, per job:\n");
  payload.assign(1024, std::byte{1});
  for (std::size_t packet : {1, 4, 16}) {
    batch.n = 20000;
    batch.packetJobs = packet;
    const Farm::Traffic before = farm.traffic();
    const auto t0 = std::chrono::steady_clock::now();
    session.run(batch);
    const double s = seconds(std::chrono::steady_clock::now() - t0);
    const Farm::Traffic t = farm.traffic().since(before);
    std::printf("  packets of %2zu: %6.2f us per job, %ld packets, %.1f MB sent\n", packet, s / 20000 * 1e6, t.packets, static_cast<double>(t.bytesSent) / 1e6);
  }
  return 0;
}
