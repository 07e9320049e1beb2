#include "evolution/evaluation_cache.hpp"

#include <stdexcept>
#include <string>

namespace gnplab::evolution {

EvaluationCache::EvaluationCache(int nodes, std::size_t capacityBytes) : m_nodes(nodes), m_capacityBytes(capacityBytes) { clear(); }

std::size_t EvaluationCache::bytes() const {
  return m_vertices.size() * sizeof(Vertex) + m_children.size() * sizeof(std::int32_t) + m_leaves.size() * sizeof(CachedEvaluation);
}

void EvaluationCache::clear() {
  m_vertices.assign(1, Vertex{});
  m_children.clear();
  m_leaves.clear();
}

std::int32_t EvaluationCache::child(std::int32_t vertex, int value) const {
  const Vertex& v = m_vertices[static_cast<std::size_t>(vertex)];
  if (value < 0 || value >= m_nodes) return kNone;
  return m_children[static_cast<std::size_t>(v.at + value)];
}

const CachedEvaluation* EvaluationCache::find(std::span<const int> connections, std::vector<std::uint8_t>* read) const {
  std::int32_t at = 0;
  for (;;) {
    const Vertex& v = m_vertices[static_cast<std::size_t>(at)];
    if (v.connection == kNone) break;  // a leaf, or nothing stored here
    const auto c = static_cast<std::size_t>(v.connection);
    if (c >= connections.size()) return nullptr;
    at = child(at, connections[c]);
    if (at == kNone) return nullptr;
  }
  const Vertex& leaf = m_vertices[static_cast<std::size_t>(at)];
  if (leaf.at == kNone) return nullptr;
  if (read) {  // the path from the root names what the evaluation read
    read->assign(connections.size(), 0);
    for (std::int32_t v = 0; m_vertices[static_cast<std::size_t>(v)].connection != kNone;) {
      const auto c = static_cast<std::size_t>(m_vertices[static_cast<std::size_t>(v)].connection);
      (*read)[c] = 1;
      v = child(v, connections[c]);
    }
  }
  return &m_leaves[static_cast<std::size_t>(leaf.at)];
}

void EvaluationCache::insert(std::span<const int> connections, std::span<const int> readOrder, const CachedEvaluation& result) {
  // At most what this evaluation can add: a vertex per connection read and the leaf, a child
  // block per connection read (the indices stay far below 2^31: the capacity bounds them).
  const std::size_t most = (readOrder.size() + 1) * sizeof(Vertex) + readOrder.size() * static_cast<std::size_t>(m_nodes) * sizeof(std::int32_t) +
                           sizeof(CachedEvaluation);
  if (bytes() + most > m_capacityBytes) {
    clear();
    ++m_restarts;
  }
  const auto contradiction = [](const std::string& what) {
    throw std::logic_error("evaluation cache: an evaluation contradicts a stored one (" + what + "): it was not a function of the connections it read");
  };
  std::int32_t at = 0;
  for (const int c : readOrder) {
    if (c < 0 || static_cast<std::size_t>(c) >= connections.size()) throw std::logic_error("evaluation cache: connection out of range");
    Vertex& v = m_vertices[static_cast<std::size_t>(at)];
    if (v.connection == kNone) {
      if (v.at != kNone) contradiction("a stored one read less");
      v.connection = c;
      v.at = static_cast<std::int32_t>(m_children.size());
      m_children.resize(m_children.size() + static_cast<std::size_t>(m_nodes), kNone);
    } else if (v.connection != c) {
      contradiction("connection " + std::to_string(c) + " read where a stored one read " + std::to_string(v.connection));
    }
    const int value = connections[static_cast<std::size_t>(c)];
    if (value < 0 || value >= m_nodes) throw std::logic_error("evaluation cache: a connection to node " + std::to_string(value));
    const auto slot = static_cast<std::size_t>(m_vertices[static_cast<std::size_t>(at)].at + value);
    if (m_children[slot] == kNone) {
      m_children[slot] = static_cast<std::int32_t>(m_vertices.size());
      m_vertices.push_back(Vertex{});  // invalidates v: it is not used past here
    }
    at = m_children[slot];
  }
  Vertex& leaf = m_vertices[static_cast<std::size_t>(at)];
  if (leaf.connection != kNone) contradiction("a stored one read more");
  if (leaf.at != kNone) {
    const CachedEvaluation& stored = m_leaves[static_cast<std::size_t>(leaf.at)];
    if (!(stored.fitness == result.fitness) || stored.worldSteps != result.worldSteps) contradiction("another fitness");
    return;
  }
  leaf.at = static_cast<std::int32_t>(m_leaves.size());
  m_leaves.push_back(result);
}

}  // namespace gnplab::evolution
