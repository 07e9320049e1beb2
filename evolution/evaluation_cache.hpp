#pragma once
/// Neutral offspring: most mutations and crossovers of a GNP individual change connections that
/// its episodes never read (unreachable nodes, branches never taken), and then the offspring
/// runs exactly as its parent did. The cache answers such an evaluation without simulating.
///
/// Why it is exact: an evaluation that makes no random draw (no fuzzy judgment, no ε-greedy
/// sub-node, no ball placed at random, no embedded controller drawing; the evaluator checks it
/// afterwards) is a function of the values of the connections it reads. Which connection it
/// reads next depends only on the values read so far, so the evaluations stored form a decision
/// tree: each inner vertex is the next connection first read, each edge one value of it, each
/// leaf an evaluation's result. An individual is looked up by following its own values from
/// the root; it reaches a leaf only if it agrees with a stored evaluation on everything that
/// evaluation read, and then it would run the same episodes step for step, whatever their seeds.
///
/// The tree takes at most `capacityBytes` of memory; full, it starts again empty (the results do
/// not depend on it, only the hits do). Lookups and insertions are made by one thread, between the
/// parallel batches.
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

namespace gnplab::evolution {

/// What a stored evaluation gives back.
struct CachedEvaluation {
  double fitness = 0.0;
  long worldSteps = 0;  ///< that its simulation took (the run counts them as if simulated again)
};

class EvaluationCache {
 public:
  /// Connections point at nodes 0 … nodes − 1; at most `capacityBytes` are kept (an inner vertex
  /// costs 8 + 4·nodes bytes, a leaf 24).
  EvaluationCache(int nodes, std::size_t capacityBytes);

  /// The stored evaluation `connections` agrees with on everything it read, or nullptr. With
  /// `read`, a hit also sets read[c] = 1 for each connection c the evaluation read, 0 for the others.
  const CachedEvaluation* find(std::span<const int> connections, std::vector<std::uint8_t>* read = nullptr) const;
  /// Store the evaluation of `connections` that read `readOrder` (each connection once, in the
  /// order first read). Throws std::logic_error if it contradicts a stored one: the evaluation
  /// was not a function of what it read.
  void insert(std::span<const int> connections, std::span<const int> readOrder, const CachedEvaluation& result);
  void clear();

  std::size_t vertices() const { return m_vertices.size(); }
  /// The memory the tree holds now.
  std::size_t bytes() const;
  /// Times the tree was full and started again.
  long restarts() const { return m_restarts; }

 private:
  static constexpr std::int32_t kNone = -1;
  struct Vertex {
    std::int32_t connection = kNone;  ///< inner: the connection it branches on; kNone: an empty slot or a leaf
    std::int32_t at = kNone;          ///< inner: its first child in m_children; a leaf: its result in m_leaves
  };
  std::int32_t child(std::int32_t vertex, int value) const;

  int m_nodes;
  std::size_t m_capacityBytes;
  std::vector<Vertex> m_vertices;          ///< vertex 0 is the root
  std::vector<std::int32_t> m_children;    ///< per inner vertex, one slot per value: the child, or kNone
  std::vector<CachedEvaluation> m_leaves;
  long m_restarts = 0;
};

}  // namespace gnplab::evolution
