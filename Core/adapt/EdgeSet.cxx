#include "adapt/EdgeSet.h"

#include <algorithm>

namespace metricalign
{

void EdgeSet::reset(std::size_t expected)
{
  std::size_t cap = 16;
  while (cap < 2 * expected)
  {
    cap *= 2;
  }
  if (slots.size() == cap)
  {
    std::fill(slots.begin(), slots.end(), kEmpty);
  }
  else
  {
    slots.assign(cap, kEmpty);
  }
  mask = cap - 1;
  count = 0;
}

std::size_t EdgeSet::slotOf(std::uint64_t key) const
{
  // Fibonacci hashing mixes the two vertex ids into the high bits.
  return static_cast<std::size_t>((key * 0x9E3779B97F4A7C15ull) >> 20) & mask;
}

bool EdgeSet::insert(std::uint64_t key)
{
  if (slots.empty() || 2 * (count + 1) > slots.size())
  {
    grow();
  }
  for (std::size_t i = slotOf(key);; i = (i + 1) & mask)
  {
    if (slots[i] == key)
    {
      return false;
    }
    if (slots[i] == kEmpty)
    {
      slots[i] = key;
      ++count;
      return true;
    }
  }
}

bool EdgeSet::contains(std::uint64_t key) const
{
  if (slots.empty())
  {
    return false;
  }
  for (std::size_t i = slotOf(key);; i = (i + 1) & mask)
  {
    if (slots[i] == key)
    {
      return true;
    }
    if (slots[i] == kEmpty)
    {
      return false;
    }
  }
}

void EdgeSet::grow()
{
  std::vector<std::uint64_t> old;
  old.swap(slots);
  slots.assign(old.empty() ? 16 : 2 * old.size(), kEmpty);
  mask = slots.size() - 1;
  count = 0;
  for (std::uint64_t k : old)
  {
    if (k != kEmpty)
    {
      insert(k);
    }
  }
}

} // namespace metricalign
