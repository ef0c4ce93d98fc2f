#include "mesh/BoxTree.h"

#include <algorithm>

namespace metricalign
{

BoxTree::BoxTree(const std::vector<Box3>& boxes, int leafSize)
{
  if (boxes.empty())
  {
    return;
  }
  std::vector<std::pair<Vec3, int>> centres(boxes.size());
  for (std::size_t i = 0; i < boxes.size(); ++i)
  {
    centres[i] = { boxes[i].center(), static_cast<int>(i) };
  }
  // Median splits leave between leafSize / 2 and leafSize items per leaf: up to
  // 2 n / (leafSize / 2) nodes.
  nodes_.reserve(4 * boxes.size() / static_cast<std::size_t>(std::max(1, leafSize)) + 4);
  items_.reserve(boxes.size());
  nodes_.emplace_back();
  build(0, centres, boxes, 0, static_cast<int>(boxes.size()), std::max(1, leafSize));
}

void BoxTree::build(int index, std::vector<std::pair<Vec3, int>>& centres,
  const std::vector<Box3>& boxes, int begin, int end, int leafSize)
{
  if (end - begin <= leafSize)
  {
    Box3 box;
    for (int k = begin; k < end; ++k)
    {
      box.extend(boxes[static_cast<std::size_t>(centres[static_cast<std::size_t>(k)].second)]);
    }
    nodes_[static_cast<std::size_t>(index)].box = box;
    nodes_[static_cast<std::size_t>(index)].first = static_cast<int>(items_.size());
    nodes_[static_cast<std::size_t>(index)].count = end - begin;
    for (int k = begin; k < end; ++k)
    {
      items_.push_back(centres[static_cast<std::size_t>(k)].second);
    }
    return;
  }
  Box3 centreBox;
  for (int k = begin; k < end; ++k)
  {
    centreBox.extend(centres[static_cast<std::size_t>(k)].first);
  }
  int axis = 0;
  centreBox.diagonal().maxCoeff(&axis);
  const int middle = begin + (end - begin) / 2;
  // Ties broken by item id: the tree (and so every query) is deterministic.
  std::nth_element(centres.begin() + begin, centres.begin() + middle, centres.begin() + end,
    [axis](const std::pair<Vec3, int>& a, const std::pair<Vec3, int>& b) {
      return a.first[axis] != b.first[axis] ? a.first[axis] < b.first[axis] : a.second < b.second;
    });
  // Children are stored next to each other: reserve both slots before recursing.
  const int left = static_cast<int>(nodes_.size());
  nodes_[static_cast<std::size_t>(index)].first = left;
  nodes_.emplace_back();
  nodes_.emplace_back();
  build(left, centres, boxes, begin, middle, leafSize);
  build(left + 1, centres, boxes, middle, end, leafSize);
  // The union of the children's boxes is the union of the items' boxes (min/max are exact),
  // without re-reading every item box on every level.
  nodes_[static_cast<std::size_t>(index)].box =
    nodes_[static_cast<std::size_t>(left)].box.merged(nodes_[static_cast<std::size_t>(left + 1)].box);
}

} // namespace metricalign
