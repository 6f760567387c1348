#pragma once
/// \file node_queue.hpp
/// Open nodes of the branch-and-bound tree. A node is stored as the bound changes that lead
/// from the root to it: a chain of `NodeData` shared with its ancestors (each link holds only the
/// changes made at one node: the branching bounds, then the propagated ones). Bounds only ever
/// tighten along a path, so the node's box is the root box intersected with every change on the
/// chain, in any order. The queue is a binary heap on the node's lower bound (best-bound
/// selection, Achterberg 2007, Sec. 6.1), ties broken towards deeper nodes.
#include <limits>
#include <memory>
#include <vector>

#include "lp/lp_result.hpp"

namespace discern::milp {

struct BoundChange {
  int col;
  double lower, upper;
};

struct NodeData {
  std::shared_ptr<const NodeData> parent;
  std::vector<BoundChange> changes;
};

struct Node {
  std::shared_ptr<const NodeData> path;     ///< changes from the root to this node
  std::shared_ptr<const lp::Basis> basis;   ///< the parent's optimal basis (warm start)
  double bound = -std::numeric_limits<double>::infinity();  ///< lower bound, minimisation form
  int depth = 0;
  // for the pseudocost update once this node's LP is solved
  int branch_col = -1;
  bool branch_up = false;
  double branch_delta = 0.0;  ///< f (down) or 1 - f (up)
  double parent_objective = 0.0;
};

/// Intersects [lo, up] with every change on the chain; returns false if a domain empties.
bool applyPath(const NodeData* path, std::vector<double>& lo, std::vector<double>& up);

class NodeQueue {
 public:
  void push(Node node);
  Node pop();  ///< the node with the smallest bound
  const Node& top() const { return heap_.front(); }
  bool empty() const { return heap_.empty(); }
  std::size_t size() const { return heap_.size(); }
  double bestBound() const;  ///< +inf when empty

 private:
  static bool worse(const Node& a, const Node& b);  ///< heap order: a below b
  std::vector<Node> heap_;
};

}  // namespace discern::milp
