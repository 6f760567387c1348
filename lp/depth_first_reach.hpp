#pragma once
/// \file depth_first_reach.hpp
/// The nodes a sparse triangular solve reaches from the nonzeros of its right-hand side, in
/// topological order: the symbolic step of a hyper-sparse solve (Gilbert & Peierls 1988;
/// Hall & McKinnon 2005). Depth-first search without recursion, as cs_reach in Davis 2006,
/// "Direct Methods for Sparse Linear Systems", ch. 3: a node is finished when every node it
/// points to is; finished nodes are put from the back of `reach` to the front, so reach[top..n)
/// lists every node before the nodes it points to (reverse postorder).
///
/// \code
///   ReachScratch scratch;
///   scratch.resize(n);
///   const int top = depthFirstReach(scratch, n, seeds, [](int s) { return s; },
///       [&](int k) { return start[k]; }, [&](int k) { return start[k + 1]; },
///       [&](int t) { return index[t]; }, [](int) { return 1; }, n / 4);
///   for (int t = top; t < n; ++t) { scratch.mark[scratch.reach[t]] = 0; /* numeric step */ }
/// \endcode
#include <vector>

namespace discern::lp {

/// The search's arrays; every mark is 0 between searches (the caller clears the marks of the
/// reach as it uses it).
struct ReachScratch {
  std::vector<char> mark;
  std::vector<int> reach, stack, next_edge;
  void resize(int n) {
    mark.assign(n, 0);
    reach.resize(n);
    stack.resize(n);
    next_edge.resize(n);
  }
};

/// The nodes reached from node_of(s) for the seeds s, through the edges t in [first(k), end(k))
/// of node k to target(t) (a negative target is no edge), into scratch.reach[top..n); returns
/// top, or -1 (marks cleared) once the finished nodes weigh (weight(k) each) more than
/// max_weight.
template <class NodeOf, class First, class End, class Target, class Weight>
int depthFirstReach(ReachScratch& scratch, int n, const std::vector<int>& seeds, NodeOf node_of,
                    First first, End end, Target target, Weight weight, long max_weight) {
  char* mark = scratch.mark.data();
  int* reach = scratch.reach.data();
  int* stack = scratch.stack.data();
  int* next_edge = scratch.next_edge.data();
  int top = n;
  long weight_reached = 0;
  for (int seed : seeds) {
    const int root = node_of(seed);
    if (mark[root]) continue;
    mark[root] = 1;
    next_edge[root] = first(root);
    int depth = 0;
    stack[0] = root;
    while (depth >= 0) {
      const int k = stack[depth];
      const int stop = end(k);
      int t = next_edge[k];
      int c = -1;
      for (; t < stop; ++t) {
        c = target(t);
        if (c >= 0 && !mark[c]) break;
      }
      if (t < stop) {
        next_edge[k] = t + 1;
        mark[c] = 1;
        next_edge[c] = first(c);
        stack[++depth] = c;
      } else {
        next_edge[k] = stop;
        --depth;
        reach[--top] = k;
        weight_reached += weight(k);
      }
    }
    if (weight_reached > max_weight) {
      for (int t = top; t < n; ++t) mark[reach[t]] = 0;
      return -1;
    }
  }
  return top;
}

}  // namespace discern::lp
