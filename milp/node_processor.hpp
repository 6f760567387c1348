#pragma once
/// \file node_processor.hpp
/// One node of the branch-and-bound search (milp/branch_and_bound.hpp), in the steps of the
/// search's "per node" list, each a function:
///
///   propagate()                   the node's box and domain propagation
///   loop:  solveAndPrune(pass)    the LP, its status, the bound test, reduced-cost tightening
///          probe(pass)            probing below the root (re-solve on fixings)
///          leaf()                 an integral LP point: offered, the node is done
///          rootRound()            root cuts and probing (re-solve after each round)
///          heuristics()           rounding, diving, the root's heuristics, the pump
///          chooseBranching()      SOS or integer branching; strong branching's deductions
///                                 tighten the node and re-solve it
///   branch(next)                  the two children: one to plunge into, the other queued
///
/// Every step returns whether the node goes on, is re-solved, or is done (pruned, a leaf, or
/// the search stopped).
///
/// \code
///   NodeProcessor(search, std::move(node)).run(next);  // next: the child to plunge into
/// \endcode
#include <optional>

#include "lp/lp_result.hpp"
#include "milp/branch_and_bound.hpp"
#include "milp/branching.hpp"
#include "milp/node_queue.hpp"
#include "milp/sos_branching.hpp"

namespace discern::milp {

class NodeProcessor {
 public:
  NodeProcessor(BranchAndBound& search, Node node) : s_(search), node_(std::move(node)) {}

  /// Processes the node; `next` receives the child the search plunges into, if any.
  void run(std::optional<Node>& next);

 private:
  enum class Step {
    Continue,  ///< go on to the next step
    Resolve,   ///< bounds changed or rows were added: solve the node's LP again
    Done,      ///< pruned, a leaf, or the search stops
  };

  /// The search stops in this node (feasibility mode: a point was found); its bound stays
  /// part of the search's bound.
  Step stopHere();
  /// The node's box and domain propagation; false if the node is empty.
  bool propagate();
  Step solveAndPrune(int pass);
  /// Step after an LP that did not end optimal (infeasible, a limit, unbounded, trouble).
  Step lpNotOptimal();
  /// The unbounded root relaxation: Unbounded if r_.x is a point and the ray moves only
  /// continuous non-SOS columns, else DualInfeasible.
  void unboundedRoot();
  Step probe(int pass);
  /// The LP point is integral and every SOS holds: it is this node's best point.
  void leaf();
  Step rootRound();
  Step heuristics();
  Step chooseBranching();
  Step strongBranchSos();
  Step strongBranchIntegers();
  /// Tightens the node by strong branching's deductions and propagates; Resolve or Done.
  Step tighten(const std::vector<BoundChange>& changes);
  /// The processed node: its own changes plus everything propagated or fixed here.
  std::shared_ptr<NodeData> processedPath() const;
  void branch(std::optional<Node>& next);
  void branchSos(std::optional<Node>& next, std::shared_ptr<const NodeData> processed,
                 Node& down, Node& up);

  BranchAndBound& s_;
  Node node_;
  lp::Result r_;
  double z_ = 0.0;  ///< the LP value, minimisation form
  SosBranch sos_branch_;
  BranchDecision decision_;
  int cut_round_ = 0;
  bool heuristics_done_ = false;
  int sb_resolves_ = 0;  ///< re-solves after strong branching's deductions
  double sos_left_bound_ = -core::kInf, sos_right_bound_ = -core::kInf;
};

}  // namespace discern::milp
