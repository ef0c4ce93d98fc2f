/// \file EdgeSet.h
/// \brief Set of undirected edges (64-bit keys of edgeKey) by open addressing with linear
/// probing: one flat array, so a membership test is usually one cache line (the node-based
/// std::unordered_set walked a chain per lookup in the reconnection sweeps).
///
/// Capacity is a power of two kept at least twice the size; slot value ~0 marks empty (no
/// edge key can be ~0: vertex ids are non-negative ints). Iteration order is never used, so
/// results do not depend on the hash.
#pragma once

#include <cstdint>
#include <vector>

namespace metricalign
{

class EdgeSet
{
public:
  /// Empties the set and sizes it for about `expected` keys.
  void reset(std::size_t expected);
  /// Inserts key; true when it was not there yet.
  bool insert(std::uint64_t key);
  bool contains(std::uint64_t key) const;
  std::size_t size() const { return count; }

private:
  static constexpr std::uint64_t kEmpty = ~std::uint64_t{ 0 };
  std::vector<std::uint64_t> slots;
  std::size_t count = 0;
  std::size_t mask = 0;
  std::size_t slotOf(std::uint64_t key) const;
  void grow();
};

} // namespace metricalign
