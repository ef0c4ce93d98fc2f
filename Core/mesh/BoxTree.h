/// \file BoxTree.h
/// \brief Static axis-aligned bounding-box tree (BVH) over items given by their boxes:
/// "which boxes contain p" and branch-and-bound nearest-item queries.
///
/// Built top-down by median split of the box centres along the widest axis, so the depth is
/// ceil(log2(n / leafSize)). Queries are const and allocation-free below depth 64.
#pragma once

#include "metric/Metric.h"

#include <Eigen/Geometry>

#include <array>
#include <limits>
#include <utility>
#include <vector>

namespace metricalign
{

using Box3 = Eigen::AlignedBox3d;

/// \brief Bounding-volume hierarchy over a fixed set of boxes (items are their indices).
class BoxTree
{
public:
  BoxTree() = default;
  /// Boxes are copied into the nodes; item ids are indices into `boxes`.
  explicit BoxTree(const std::vector<Box3>& boxes, int leafSize = 4);

  bool empty() const { return nodes_.empty(); }
  const Box3& bounds() const { return nodes_.front().box; }

  /// Calls visit(item) for every item whose box contains p, until visit returns false.
  template <typename Visit>
  void visitContaining(const Vec3& p, Visit&& visit) const;

  /// Item minimising distance2(item) (exact squared distance to the item); items whose box is
  /// farther than the best so far are never asked. Returns {-1, +inf} on an empty tree.
  template <typename Distance2>
  std::pair<int, double> nearest(const Vec3& p, Distance2&& distance2) const;

private:
  struct Node
  {
    Box3 box;
    int first = 0; ///< internal: left child (right child is first + 1); leaf: first item slot
    int count = 0; ///< number of items for a leaf, 0 for an internal node
  };

  /// Fills the already allocated node `index` with items [begin, end) of `centres`.
  void build(int index, std::vector<std::pair<Vec3, int>>& centres, const std::vector<Box3>& boxes,
    int begin, int end, int leafSize);

  std::vector<Node> nodes_;
  std::vector<int> items_;
};

template <typename Visit>
void BoxTree::visitContaining(const Vec3& p, Visit&& visit) const
{
  if (nodes_.empty())
  {
    return;
  }
  std::array<int, 128> stack;
  int top = 0;
  stack[static_cast<std::size_t>(top++)] = 0;
  while (top > 0)
  {
    const Node& node = nodes_[static_cast<std::size_t>(stack[static_cast<std::size_t>(--top)])];
    if (!node.box.contains(p))
    {
      continue;
    }
    if (node.count > 0)
    {
      for (int k = node.first; k < node.first + node.count; ++k)
      {
        if (!visit(items_[static_cast<std::size_t>(k)]))
        {
          return;
        }
      }
    }
    else
    {
      stack[static_cast<std::size_t>(top++)] = node.first + 1;
      stack[static_cast<std::size_t>(top++)] = node.first;
    }
  }
}

template <typename Distance2>
std::pair<int, double> BoxTree::nearest(const Vec3& p, Distance2&& distance2) const
{
  std::pair<int, double> best{ -1, std::numeric_limits<double>::infinity() };
  if (nodes_.empty())
  {
    return best;
  }
  std::array<std::pair<int, double>, 128> stack;
  int top = 0;
  stack[static_cast<std::size_t>(top++)] = { 0, nodes_.front().box.squaredExteriorDistance(p) };
  while (top > 0)
  {
    const auto entry = stack[static_cast<std::size_t>(--top)];
    if (entry.second >= best.second)
    {
      continue;
    }
    const Node& node = nodes_[static_cast<std::size_t>(entry.first)];
    if (node.count > 0)
    {
      for (int k = node.first; k < node.first + node.count; ++k)
      {
        const int item = items_[static_cast<std::size_t>(k)];
        const double d2 = distance2(item);
        if (d2 < best.second)
        {
          best = { item, d2 };
        }
      }
      continue;
    }
    const int left = node.first;
    const double dl = nodes_[static_cast<std::size_t>(left)].box.squaredExteriorDistance(p);
    const double dr = nodes_[static_cast<std::size_t>(left + 1)].box.squaredExteriorDistance(p);
    // Push the farther child first so the nearer one is searched first.
    if (dl <= dr)
    {
      stack[static_cast<std::size_t>(top++)] = { left + 1, dr };
      stack[static_cast<std::size_t>(top++)] = { left, dl };
    }
    else
    {
      stack[static_cast<std::size_t>(top++)] = { left, dl };
      stack[static_cast<std::size_t>(top++)] = { left + 1, dr };
    }
  }
  return best;
}

} // namespace metricalign
