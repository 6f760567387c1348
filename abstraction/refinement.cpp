#include "abstraction/refinement.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "abstraction/partition.hpp"
#include "core/error.hpp"
#include "core/parallel.hpp"

namespace discern::abstraction {
namespace {

/// A region while refining: its box, which faces are outer (lo face k at k, hi face at n + k),
/// and per function its samples and its abstraction.
struct Node {
  Box box;
  std::vector<char> outer;
  std::vector<std::vector<std::size_t>> members;  ///< per function
  std::vector<BoxAbstraction> a;                  ///< per function
  double score = 0.0;     ///< the largest theta (each function's in units of its f_D band)
  bool done = false;      ///< every function meets the target
  bool final = false;     ///< no split possible
};

class Refiner {
 public:
  Refiner(const std::vector<const DataDrivenBounds*>& bounds, const RefinementOptions& opt)
      : bounds_(bounds), opt_(opt), n_(bounds.front()->dim()) {
    for (const DataDrivenBounds* b : bounds) {
      const SampleSet& s = b->samples();
      std::vector<double> up(s.size()), lo(s.size()), band(s.size());
      b->upper(s.inputs().data(), s.size(), up.data());
      b->lower(s.inputs().data(), s.size(), lo.data());
      double mean = 0.0;
      for (std::size_t j = 0; j < s.size(); ++j) {
        band[j] = up[j] - lo[j];
        mean += band[j] / static_cast<double>(s.size());
      }
      const double range = s.maxOutput() - s.minOutput();
      unit_.push_back(mean > 0.0 ? mean : range > 0.0 ? range : 1.0);
      fd_band_.push_back(std::move(band));
    }
  }

  std::size_t functions() const { return bounds_.size(); }

  /// The node of `box` for `members`: outer faces moved to the samples plus the margin, then
  /// Algorithm 2 for every function and the target.
  Node make(Box box, std::vector<char> outer, std::vector<std::vector<std::size_t>> members) const {
    Node node;
    for (int k = 0; k < n_; ++k) {
      const std::vector<double> v = coordinates(members, k);
      double gap = 0.0;  // the largest empty slab between the samples along k
      for (std::size_t i = 1; i < v.size(); ++i) gap = std::max(gap, v[i] - v[i - 1]);
      if (outer[k]) box.lo[k] = std::max(box.lo[k], v.front() - opt_.margin - gap);
      if (outer[n_ + k]) box.hi[k] = std::min(box.hi[k], v.back() + opt_.margin + gap);
    }
    node.done = true;
    for (std::size_t f = 0; f < functions(); ++f) {
      node.a.push_back(abstractBox(*bounds_[f], box, opt_.abstraction));
      const SampleSet& s = bounds_[f]->samples();
      double band = 0.0, fd = 0.0;
      for (std::size_t j : members[f]) {
        band = std::max(band, node.a[f].planes.gap(s.q(j)));
        fd = std::max(fd, fd_band_[f][j]);
      }
      if (!(fd > 0.0 && band <= opt_.band_ratio * fd)) node.done = false;
      node.score = std::max(node.score, node.a[f].theta / unit_[f]);
    }
    node.box = std::move(box);
    node.outer = std::move(outer);
    node.members = std::move(members);
    return node;
  }

  /// The best split of `node` (every input tried); false if none is possible.
  bool split(const Node& node, Node& left, Node& right) const {
    struct Candidate {
      int k;
      double at;
      std::vector<std::vector<std::size_t>> lo, hi;
    };
    std::vector<Candidate> cand;
    for (int k = 0; k < n_; ++k) {
      Candidate c{k, 0.0, {}, {}};
      if (median(node, k, c.at, c.lo, c.hi)) cand.push_back(std::move(c));
    }
    if (cand.empty()) return false;
    std::vector<Node> child(2 * cand.size());
    core::parallelFor(child.size(), opt_.threads, 1, [&](std::size_t b, std::size_t e, int) {
      for (std::size_t i = b; i < e; ++i) {
        const Candidate& c = cand[i / 2];
        Box box = node.box;
        std::vector<char> outer = node.outer;
        if (i % 2 == 0) {
          box.hi[c.k] = c.at;
          outer[n_ + c.k] = 0;
        } else {
          box.lo[c.k] = c.at;
          outer[c.k] = 0;
        }
        child[i] = make(std::move(box), std::move(outer), i % 2 == 0 ? c.lo : c.hi);
      }
    });
    std::size_t best = 0;
    for (std::size_t c = 1; c < cand.size(); ++c)
      if (std::max(child[2 * c].score, child[2 * c + 1].score) <
          std::max(child[2 * best].score, child[2 * best + 1].score))
        best = c;
    left = std::move(child[2 * best]);
    right = std::move(child[2 * best + 1]);
    return true;
  }

 private:
  /// Every function's sample coordinates along k, sorted.
  std::vector<double> coordinates(const std::vector<std::vector<std::size_t>>& members, int k) const {
    std::vector<double> v;
    for (std::size_t f = 0; f < functions(); ++f)
      for (std::size_t j : members[f]) v.push_back(bounds_[f]->samples().q(j)[k]);
    std::sort(v.begin(), v.end());
    return v;
  }

  /// The median split along k of the node's samples, between two distinct values, leaving every
  /// function at least min_points samples on each side.
  bool median(const Node& node, int k, double& at, std::vector<std::vector<std::size_t>>& lo,
              std::vector<std::vector<std::size_t>>& hi) const {
    const std::vector<double> v = coordinates(node.members, k);
    const std::size_t m = v.size() / 2;
    auto distance = [m](std::size_t i) { return i > m ? i - m : m - i; };
    std::vector<std::size_t> cuts;  // i with v[i-1] < v[i], nearest the middle first
    for (std::size_t i = 1; i < v.size(); ++i)
      if (v[i - 1] < v[i]) cuts.push_back(i);
    std::stable_sort(cuts.begin(), cuts.end(), [&](std::size_t a, std::size_t b) { return distance(a) < distance(b); });
    const std::size_t need = static_cast<std::size_t>(opt_.min_points > 0 ? opt_.min_points : 2 * n_ + 1);
    for (std::size_t i : cuts) {
      at = 0.5 * (v[i - 1] + v[i]);
      lo.assign(functions(), {});
      hi.assign(functions(), {});
      bool ok = true;
      for (std::size_t f = 0; f < functions() && ok; ++f) {
        for (std::size_t j : node.members[f]) (bounds_[f]->samples().q(j)[k] < at ? lo[f] : hi[f]).push_back(j);
        ok = lo[f].size() >= need && hi[f].size() >= need;
      }
      if (ok) return true;
      if (distance(i) > m / 2) break;  // far from the middle: the children would be too uneven
    }
    return false;
  }

  const std::vector<const DataDrivenBounds*>& bounds_;
  const RefinementOptions& opt_;
  int n_;
  std::vector<std::vector<double>> fd_band_;  ///< per function, f_up_D - f_lo_D at each sample
  std::vector<double> unit_;                  ///< per function, the mean of that band
};

/// The starting nodes: the cells of `pieces` over `bound` with samples, a face shared when the
/// cell beyond it has samples too.
std::vector<Node> startNodes(const Refiner& refiner, const std::vector<const DataDrivenBounds*>& bounds,
                             const Box& bound, const std::vector<int>& pieces, int threads) {
  const int n = bound.dim();
  const std::vector<Box> cells = divideBox(bound, pieces);
  std::vector<std::vector<std::vector<std::size_t>>> members(cells.size(),
                                                             std::vector<std::vector<std::size_t>>(bounds.size()));
  std::vector<char> used(cells.size(), 0);
  for (std::size_t f = 0; f < bounds.size(); ++f) {
    const SampleSet& s = bounds[f]->samples();
    for (std::size_t j = 0; j < s.size(); ++j) {
      std::size_t c = 0, stride = 1;
      for (int k = 0; k < n; ++k) {
        const double w = bound.hi[k] - bound.lo[k];
        int i = w > 0.0 ? static_cast<int>(std::floor((s.q(j)[k] - bound.lo[k]) / w * pieces[k])) : 0;
        i = std::clamp(i, 0, pieces[k] - 1);
        c += stride * static_cast<std::size_t>(i);
        stride *= static_cast<std::size_t>(pieces[k]);
      }
      members[c][f].push_back(j);
      used[c] = 1;
    }
  }
  std::vector<std::size_t> start;
  for (std::size_t c = 0; c < cells.size(); ++c)
    if (used[c]) start.push_back(c);
  std::vector<Node> nodes(start.size());
  core::parallelFor(start.size(), threads, 1, [&](std::size_t b, std::size_t e, int) {
    for (std::size_t r = b; r < e; ++r) {
      const std::size_t c = start[r];
      std::vector<char> outer(2 * static_cast<std::size_t>(n), 1);
      std::size_t stride = 1;
      for (int k = 0; k < n; ++k) {
        const int i = static_cast<int>((c / stride) % static_cast<std::size_t>(pieces[k]));
        if (i > 0 && used[c - stride]) outer[k] = 0;
        if (i + 1 < pieces[k] && used[c + stride]) outer[n + k] = 0;
        stride *= static_cast<std::size_t>(pieces[k]);
      }
      nodes[r] = refiner.make(cells[c], std::move(outer), members[c]);
    }
  });
  return nodes;
}

/// The refined regions of function f as a PwaAbstraction.
PwaAbstraction collect(const std::vector<Node>& nodes, std::size_t f, const DataDrivenBounds& bounds, const Box& bound,
                       const std::vector<int>& pieces, const RefinementOptions& opt, const InputScaling& scaling,
                       double delta_q) {
  const SampleSet& s = bounds.samples();
  PwaAbstraction out = emptyAbstraction(bounds, opt.abstraction, scaling, delta_q, pieces, bound, opt.margin,
                                        opt.min_points, true);
  out.max_regions = opt.max_regions;
  out.band_ratio = opt.band_ratio;
  for (const Node& node : nodes) {
    PwaRegion reg;
    reg.box = node.box;
    boxToHalfspaces(reg.box, reg.S, reg.beta);
    setRegionAbstraction(reg, node.a[f]);
    reg.stats = regionStats(reg, s, node.members[f], out.output_range);
    out.regions.push_back(std::move(reg));
  }
  return out;
}

}  // namespace

std::vector<PwaAbstraction> refinePartitionJoint(const std::vector<const DataDrivenBounds*>& bounds, const Box& bound,
                                                 const RefinementOptions& opt,
                                                 const std::vector<InputScaling>& scaling, double delta_q) {
  if (bounds.empty() || bounds.size() != scaling.size())
    throw core::InputError("refinePartitionJoint: one scaling per function expected");
  const int n = bounds.front()->dim();
  for (const DataDrivenBounds* b : bounds)
    if (b->dim() != n || bound.dim() != n)
      throw core::InputError("refinePartition: the functions' and the box's dimensions differ");
  if (opt.max_regions < 1) throw core::InputError({}, 0, "max regions", "the budget of regions must be >= 1");
  const std::vector<int> pieces = opt.pieces.empty() ? std::vector<int>(n, 1) : opt.pieces;
  const Refiner refiner(bounds, opt);
  std::vector<Node> nodes = startNodes(refiner, bounds, bound, pieces, opt.threads);
  while (static_cast<int>(nodes.size()) < opt.max_regions) {
    std::size_t worst = nodes.size();
    for (std::size_t i = 0; i < nodes.size(); ++i)
      if (!nodes[i].done && !nodes[i].final && (worst == nodes.size() || nodes[i].score > nodes[worst].score))
        worst = i;
    if (worst == nodes.size()) break;
    Node left, right;
    if (!refiner.split(nodes[worst], left, right)) {
      nodes[worst].final = true;
      continue;
    }
    nodes[worst] = std::move(left);
    nodes.push_back(std::move(right));
  }
  std::vector<PwaAbstraction> out;
  for (std::size_t f = 0; f < bounds.size(); ++f)
    out.push_back(collect(nodes, f, *bounds[f], bound, pieces, opt, scaling[f], delta_q));
  return out;
}

PwaAbstraction refinePartition(const DataDrivenBounds& bounds, const Box& bound, const RefinementOptions& opt,
                               const InputScaling& scaling, double delta_q) {
  return refinePartitionJoint({&bounds}, bound, opt, {scaling}, delta_q).front();
}

}  // namespace discern::abstraction
