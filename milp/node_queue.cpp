#include "milp/node_queue.hpp"

#include <algorithm>
#include <limits>

namespace discern::milp {

bool applyPath(const NodeData* path, std::vector<double>& lo, std::vector<double>& up) {
  bool ok = true;
  for (const NodeData* d = path; d != nullptr; d = d->parent.get())
    for (const BoundChange& c : d->changes) {
      lo[c.col] = std::max(lo[c.col], c.lower);
      up[c.col] = std::min(up[c.col], c.upper);
      if (lo[c.col] > up[c.col]) ok = false;
    }
  return ok;
}

bool NodeQueue::worse(const Node& a, const Node& b) {
  if (a.bound != b.bound) return a.bound > b.bound;
  return a.depth < b.depth;
}

void NodeQueue::push(Node node) {
  heap_.push_back(std::move(node));
  std::push_heap(heap_.begin(), heap_.end(), worse);
}

Node NodeQueue::pop() {
  std::pop_heap(heap_.begin(), heap_.end(), worse);
  Node n = std::move(heap_.back());
  heap_.pop_back();
  return n;
}

double NodeQueue::bestBound() const {
  return heap_.empty() ? std::numeric_limits<double>::infinity() : heap_.front().bound;
}

}  // namespace discern::milp
