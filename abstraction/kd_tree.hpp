#pragma once
/// \file kd_tree.hpp
/// A static k-d tree over points in R^n: each node holds a contiguous range of the permuted
/// points and their bounding box. Users attach per-node aggregates (e.g. the smallest
/// p_j + eps_t,j below a node) with nodeMinimum / nodeMaximum and prune with the box distances
/// of norm.hpp. Built by splitting the widest box side at the median (leaves hold at most
/// `leaf_size` points); children always have larger node indices than their parent.
#include <cstddef>
#include <span>
#include <vector>

namespace discern::abstraction {

class KdTree {
 public:
  struct Node {
    std::size_t begin = 0, end = 0;  ///< range of positions [begin, end)
    int left = -1, right = -1;       ///< children (-1 for a leaf)
    bool leaf() const { return left < 0; }
  };

  KdTree() = default;
  /// points: row-major count x dim.
  KdTree(const double* points, std::size_t count, int dim, int leaf_size = 16);

  int dim() const { return dim_; }
  std::size_t size() const { return order_.size(); }
  std::size_t numNodes() const { return nodes_.size(); }
  const Node& node(int id) const { return nodes_[id]; }
  const double* lo(int id) const { return box_lo_.data() + static_cast<std::size_t>(id) * dim_; }
  const double* hi(int id) const { return box_hi_.data() + static_cast<std::size_t>(id) * dim_; }

  /// Original index of the point at a position.
  std::size_t original(std::size_t position) const { return order_[position]; }
  const std::vector<std::size_t>& order() const { return order_; }
  /// Point at a position (a permuted copy, for locality).
  const double* point(std::size_t position) const {
    return points_.data() + position * static_cast<std::size_t>(dim_);
  }

  /// Per-node minimum (maximum) of values given per position.
  std::vector<double> nodeMinimum(std::span<const double> value_by_position) const;
  std::vector<double> nodeMaximum(std::span<const double> value_by_position) const;

 private:
  int build(std::size_t begin, std::size_t end, int leaf_size);

  int dim_ = 0;
  std::vector<double> points_;
  std::vector<std::size_t> order_;
  std::vector<Node> nodes_;
  std::vector<double> box_lo_, box_hi_;
};

}  // namespace discern::abstraction
