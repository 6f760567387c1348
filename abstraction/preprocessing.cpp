#include "abstraction/preprocessing.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <list>
#include <unordered_map>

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
  const int n = s.dim();
  if (N == 0) return r;

  // Cell side: cell_factor * delta_q, or (cell_factor = 0, the default) the larger of
  // 2 delta_q and the side that holds about `points_per_cell` points if the data filled their
  // box evenly (sparse data: fewer probes). For delta_q = 0 only exact duplicates merge, and
  // any side works.
  std::vector<double> lo, hi;
  s.inputRange(lo, hi);
  double even = 0.0;
  {
    double volume = 1.0, w = 0.0;
    int used = 0;
    for (int k = 0; k < n; ++k)
      if (hi[k] > lo[k]) {
        volume *= hi[k] - lo[k];
        w = std::max(w, hi[k] - lo[k]);
        ++used;
      }
    if (used > 0) even = std::min(w, std::pow(volume * opt.points_per_cell / static_cast<double>(N), 1.0 / used));
  }
  double side = opt.cell_factor > 0.0 ? opt.delta_q * opt.cell_factor : std::max(2.0 * opt.delta_q, even);
  if (!(side > 0.0)) side = even > 0.0 ? even : 1.0;
  auto cellCoord = [&](double x, int k) { return static_cast<std::int64_t>(std::floor((x - lo[k]) / side)); };
  // A 64-bit key mixed from the cell coordinates. Two cells may share a key (a hash
  // collision): their points then share a bucket, which only adds candidates that the exact
  // test rejects, so the clusters do not change.
  auto keyOf = [&](const std::int64_t* c) {
    std::uint64_t h = 0x9e3779b97f4a7c15ull;
    for (int k = 0; k < n; ++k) {
      h ^= static_cast<std::uint64_t>(c[k]) * 0xbf58476d1ce4e5b9ull;
      h = (h << 31) | (h >> 33);
      h *= 0x94d049bb133111ebull;
    }
    return h ^ (h >> 29);
  };

  // Buckets: the points sorted by (key, index), so each bucket is a run of increasing indices
  // in `members`; an open-addressing table maps a key to its run.
  std::vector<std::pair<std::uint64_t, std::size_t>> keyed(N);
  {
    std::vector<std::int64_t> cc(n);
    for (std::size_t j = 0; j < N; ++j) {
      for (int k = 0; k < n; ++k) cc[k] = cellCoord(s.q(j)[k], k);
      keyed[j] = {keyOf(cc.data()), j};
    }
  }
  std::sort(keyed.begin(), keyed.end());
  std::vector<std::size_t> members(N);
  for (std::size_t i = 0; i < N; ++i) members[i] = keyed[i].second;
  struct Slot {
    std::uint64_t key = 0;
    std::size_t begin = 0, end = 0;  // end == 0: empty slot (runs are never empty)
  };
  std::size_t capacity = 16;
  while (capacity < 2 * N) capacity *= 2;
  std::vector<Slot> table(capacity);
  const std::size_t mask = capacity - 1;
  for (std::size_t i = 0; i < N;) {
    std::size_t e = i + 1;
    while (e < N && keyed[e].first == keyed[i].first) ++e;
    std::size_t slot = keyed[i].first & mask;
    while (table[slot].end != 0) slot = (slot + 1) & mask;
    table[slot] = Slot{keyed[i].first, i, e};
    i = e;
  }
  keyed.clear();
  keyed.shrink_to_fit();
  auto findRun = [&](std::uint64_t key) -> const Slot* {
    for (std::size_t slot = key & mask;; slot = (slot + 1) & mask) {
      if (table[slot].end == 0) return nullptr;
      if (table[slot].key == key) return &table[slot];
    }
  };
  std::vector<char> removed(N, 0);

  // Runs the ball around a mean touches. A point within delta_q of the mean in any of the
  // three norms is within delta_q in the inf-norm, so each coordinate lies in
  // [mu_k - delta_q, mu_k + delta_q] (widened by cell_slack and a few ulps against rounding).
  std::vector<const Slot*> near;
  std::vector<std::size_t> cursor;  // position in `members` of each near run
  std::vector<std::int64_t> first(n), last(n), probe(n);
  const double reach = opt.delta_q * (1.0 + opt.cell_slack);
  auto gatherNear = [&](const double* mean, std::size_t pos) {
    near.clear();
    cursor.clear();
    for (int k = 0; k < n; ++k) {
      const double rk = reach + 1e-12 * (1.0 + std::abs(mean[k]));
      first[k] = cellCoord(mean[k] - rk, k);
      last[k] = cellCoord(mean[k] + rk, k);
      probe[k] = first[k];
    }
    for (;;) {
      const Slot* run = findRun(keyOf(probe.data()));
      if (run && std::find(near.begin(), near.end(), run) == near.end()) {
        near.push_back(run);
        cursor.push_back(static_cast<std::size_t>(
            std::lower_bound(members.begin() + run->begin, members.begin() + run->end, pos) - members.begin()));
      }
      int k = 0;
      while (k < n && probe[k] == last[k]) {
        probe[k] = first[k];
        ++k;
      }
      if (k == n) break;
      ++probe[k];
    }
  };

  std::size_t seed = 0;
  for (;;) {
    while (seed < N && removed[seed]) ++seed;
    if (seed == N) break;
    Cluster c(n);
    c.add(s, seed);
    removed[seed] = 1;
    std::size_t pos = seed + 1;  // the scan of lines 4-11 has reached index pos
    gatherNear(c.mean(), pos);
    for (;;) {
      // The next remaining index >= pos in the touched runs that passes the test of line 5;
      // the points it skips fail the same test in the transcription (those outside these runs
      // fail it as well).
      std::size_t next = N;
      for (;;) {
        std::size_t cand = N;
        int from = -1;
        for (std::size_t c2 = 0; c2 < near.size(); ++c2) {
          std::size_t& cur = cursor[c2];
          const std::size_t end = near[c2]->end;
          while (cur < end && removed[members[cur]]) ++cur;
          if (cur < end && members[cur] < cand) {
            cand = members[cur];
            from = static_cast<int>(c2);
          }
        }
        if (from < 0) break;
        ++cursor[from];
        if (distance(opt.norm, s.q(cand), c.mean(), n) <= opt.delta_q) {
          next = cand;
          break;
        }
      }
      if (next == N) break;
      c.add(s, next);
      removed[next] = 1;
      pos = next + 1;
      gatherNear(c.mean(), pos);  // the mean moved
    }
    emit(s, c, opt.norm, r);
  }
  return r;
}

}  // namespace discern::abstraction
