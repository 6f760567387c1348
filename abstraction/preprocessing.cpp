#include "abstraction/preprocessing.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <list>
#include <utility>

#include "core/error.hpp"

namespace discern::abstraction {
namespace {

/// The running cluster: members in the order they joined, the sum of their inputs, and the mean
/// mu_{D_N} = sum / count used in the test of Alg. 1 line 5. Both implementations use this class,
/// so they compute the same means bit for bit.
class Cluster {
 public:
  explicit Cluster(int n) : sum_(n, 0.0), mean_(n, 0.0) {}
  void add(const SampleSet& s, std::size_t j) {
    members_.push_back(j);
    const double* q = s.q(j);
    for (std::size_t k = 0; k < sum_.size(); ++k) sum_[k] += q[k];
    const double c = static_cast<double>(members_.size());
    for (std::size_t k = 0; k < sum_.size(); ++k) mean_[k] = sum_[k] / c;
  }
  const double* mean() const { return mean_.data(); }
  const std::vector<std::size_t>& members() const { return members_; }

 private:
  std::vector<double> sum_, mean_;
  std::vector<std::size_t> members_;
};

/// Eq. (16) plus the members' own noise (see the header), appended to `out`.
void emit(const SampleSet& s, const Cluster& c, Norm norm, PreprocessResult& out) {
  const int n = s.dim();
  const double count = static_cast<double>(c.members().size());
  double sum_p = 0.0;
  for (std::size_t j : c.members()) sum_p += s.p(j);
  const double mu_p = sum_p / count;
  const double* mu_q = c.mean();
  double eq = 0.0, ep = 0.0;
  for (std::size_t j : c.members()) {
    eq = std::max(eq, distance(norm, s.q(j), mu_q, n) + s.epsQ(j));
    ep = std::max(ep, std::abs(s.p(j) - mu_p) + s.epsP(j));
  }
  const std::size_t id = out.merged.size();
  out.merged.add(std::span<const double>(mu_q, n), mu_p, eq, ep);
  out.cluster_size.push_back(c.members().size());
  for (std::size_t j : c.members()) out.cluster[j] = id;
}

void check(const PreprocessOptions& opt) {
  if (!std::isfinite(opt.delta_q) || opt.delta_q < 0.0)
    throw core::InputError({}, 0, "delta_q", "must be finite and >= 0");
}

PreprocessResult start(const SampleSet& s) {
  PreprocessResult r;
  r.merged = SampleSet(s.dim());
  r.merged.input_names = s.input_names;
  r.merged.output_name = s.output_name;
  r.cluster.assign(s.size(), 0);
  return r;
}

/// Grid cell side: cell_factor * delta_q, or (cell_factor = 0, the default) the larger of
/// 2 delta_q and the side that holds about `points_per_cell` points if the data filled their
/// box evenly (sparse data: fewer probes). For delta_q = 0 only exact duplicates merge, and
/// any side works.
double cellSide(const std::vector<double>& lo, const std::vector<double>& hi, std::size_t N,
                const PreprocessOptions& opt) {
  double even = 0.0, volume = 1.0, w = 0.0;
  int used = 0;
  for (std::size_t k = 0; k < lo.size(); ++k)
    if (hi[k] > lo[k]) {
      volume *= hi[k] - lo[k];
      w = std::max(w, hi[k] - lo[k]);
      ++used;
    }
  if (used > 0) even = std::min(w, std::pow(volume * opt.points_per_cell / static_cast<double>(N), 1.0 / used));
  const double side = opt.cell_factor > 0.0 ? opt.delta_q * opt.cell_factor : std::max(2.0 * opt.delta_q, even);
  if (side > 0.0) return side;
  return even > 0.0 ? even : 1.0;
}

/// The points in a hash grid of cells of side `side`. Buckets: the points sorted by (cell key,
/// index), so each bucket is a run of increasing indices in `members_`; an open-addressing
/// table maps a key to its run. A search selects the runs a ball touches, each with a cursor
/// at its first index >= the scan position, and hands out their indices in increasing order.
class CellGrid {
 public:
  CellGrid(const SampleSet& s, std::vector<double> lo, double side)
      : n_(s.dim()), lo_(std::move(lo)), side_(side), first_(n_), last_(n_), probe_(n_) {
    const std::size_t N = s.size();
    std::vector<std::pair<std::uint64_t, std::size_t>> keyed(N);
    for (std::size_t j = 0; j < N; ++j) {
      for (int k = 0; k < n_; ++k) probe_[k] = cellCoord(s.q(j)[k], k);
      keyed[j] = {keyOf(probe_.data()), j};
    }
    std::sort(keyed.begin(), keyed.end());
    members_.resize(N);
    for (std::size_t i = 0; i < N; ++i) members_[i] = keyed[i].second;
    std::size_t capacity = 16;
    while (capacity < 2 * N) capacity *= 2;
    table_.resize(capacity);
    mask_ = capacity - 1;
    for (std::size_t i = 0; i < N;) {
      std::size_t e = i + 1;
      while (e < N && keyed[e].first == keyed[i].first) ++e;
      std::size_t slot = keyed[i].first & mask_;
      while (table_[slot].end != 0) slot = (slot + 1) & mask_;
      table_[slot] = Slot{keyed[i].first, i, e};
      i = e;
    }
  }

  /// Selects the runs of the cells that the box [mean - reach, mean + reach] touches (a few
  /// ulps wider against rounding), each from its first index >= pos.
  void gatherNear(const double* mean, double reach, std::size_t pos) {
    near_.clear();
    cursor_.clear();
    for (int k = 0; k < n_; ++k) {
      const double rk = reach + 1e-12 * (1.0 + std::abs(mean[k]));
      first_[k] = cellCoord(mean[k] - rk, k);
      last_[k] = cellCoord(mean[k] + rk, k);
      probe_[k] = first_[k];
    }
    for (;;) {
      const Slot* run = findRun(keyOf(probe_.data()));
      if (run && std::find(near_.begin(), near_.end(), run) == near_.end()) {
        near_.push_back(run);
        cursor_.push_back(static_cast<std::size_t>(
            std::lower_bound(members_.begin() + run->begin, members_.begin() + run->end, pos) - members_.begin()));
      }
      int k = 0;
      while (k < n_ && probe_[k] == last_[k]) {
        probe_[k] = first_[k];
        ++k;
      }
      if (k == n_) break;
      ++probe_[k];
    }
  }

  /// The smallest index not removed among the selected runs, then past it; size() if none.
  std::size_t nextCandidate(const std::vector<char>& removed) {
    std::size_t cand = members_.size();
    int from = -1;
    for (std::size_t r = 0; r < near_.size(); ++r) {
      std::size_t& cur = cursor_[r];
      const std::size_t end = near_[r]->end;
      while (cur < end && removed[members_[cur]]) ++cur;
      if (cur < end && members_[cur] < cand) {
        cand = members_[cur];
        from = static_cast<int>(r);
      }
    }
    if (from >= 0) ++cursor_[from];
    return cand;
  }

 private:
  struct Slot {
    std::uint64_t key = 0;
    std::size_t begin = 0, end = 0;  // end == 0: empty slot (runs are never empty)
  };

  std::int64_t cellCoord(double x, int k) const {
    return static_cast<std::int64_t>(std::floor((x - lo_[k]) / side_));
  }
  /// A 64-bit key mixed from the cell coordinates. Two cells may share a key (a hash
  /// collision): their points then share a bucket, which only adds candidates that the exact
  /// test rejects, so the clusters do not change.
  std::uint64_t keyOf(const std::int64_t* c) const {
    std::uint64_t h = 0x9e3779b97f4a7c15ull;
    for (int k = 0; k < n_; ++k) {
      h ^= static_cast<std::uint64_t>(c[k]) * 0xbf58476d1ce4e5b9ull;
      h = (h << 31) | (h >> 33);
      h *= 0x94d049bb133111ebull;
    }
    return h ^ (h >> 29);
  }
  const Slot* findRun(std::uint64_t key) const {
    for (std::size_t slot = key & mask_;; slot = (slot + 1) & mask_) {
      if (table_[slot].end == 0) return nullptr;
      if (table_[slot].key == key) return &table_[slot];
    }
  }

  int n_;
  std::vector<double> lo_;
  double side_;
  std::vector<std::size_t> members_;
  std::vector<Slot> table_;
  std::size_t mask_ = 0;
  std::vector<const Slot*> near_;
  std::vector<std::size_t> cursor_;  // position in members_ of each near run
  std::vector<std::int64_t> first_, last_, probe_;
};

}  // namespace

PreprocessResult preprocessDirect(const SampleSet& s, const PreprocessOptions& opt) {
  check(opt);
  PreprocessResult r = start(s);
  std::list<std::size_t> remaining;  // D, in order
  for (std::size_t j = 0; j < s.size(); ++j) remaining.push_back(j);
  while (!remaining.empty()) {                        // line 2
    Cluster c(s.dim());
    c.add(s, remaining.front());                      // line 3: D_N = {D^1}
    remaining.pop_front();
    for (auto it = remaining.begin(); it != remaining.end();) {  // lines 4-11
      if (distance(opt.norm, s.q(*it), c.mean(), s.dim()) <= opt.delta_q) {
        c.add(s, *it);                                // line 6: add D^i to D_N
        it = remaining.erase(it);                     // line 7
      } else {
        ++it;                                         // line 9
      }
    }
    emit(s, c, opt.norm, r);                          // lines 12-13, eq. (16)
  }
  return r;
}

PreprocessResult preprocess(const SampleSet& s, const PreprocessOptions& opt) {
  check(opt);
  PreprocessResult r = start(s);
  const std::size_t N = s.size();
  if (N == 0) return r;
  std::vector<double> lo, hi;
  s.inputRange(lo, hi);
  CellGrid grid(s, lo, cellSide(lo, hi, N, opt));
  // A point within delta_q of the mean in any of the three norms is within delta_q in the
  // inf-norm, so each coordinate lies in [mu_k - delta_q, mu_k + delta_q] (widened by
  // cell_slack against rounding).
  const double reach = opt.delta_q * (1.0 + opt.cell_slack);
  std::vector<char> removed(N, 0);  // members of a cluster have left D
  std::size_t seed = 0;
  for (;;) {  // line 2: while D is not empty
    while (seed < N && removed[seed]) ++seed;
    if (seed == N) break;
    Cluster c(s.dim());
    c.add(s, seed);  // line 3: D_N = {D^1}
    removed[seed] = 1;
    grid.gatherNear(c.mean(), reach, seed + 1);
    for (;;) {  // lines 4-11, from the scan position on
      // The next remaining index in the touched runs that passes the test of line 5; the
      // points it skips fail the same test in the transcription (those outside these runs fail
      // it as well).
      std::size_t next = N;
      for (std::size_t cand; (cand = grid.nextCandidate(removed)) < N;)
        if (distance(opt.norm, s.q(cand), c.mean(), s.dim()) <= opt.delta_q) {
          next = cand;
          break;
        }
      if (next == N) break;
      c.add(s, next);  // lines 6-7
      removed[next] = 1;
      grid.gatherNear(c.mean(), reach, next + 1);  // the mean moved
    }
    emit(s, c, opt.norm, r);  // lines 12-13, eq. (16)
  }
  return r;
}

}  // namespace discern::abstraction
