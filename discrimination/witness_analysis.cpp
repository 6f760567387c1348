#include "discrimination/witness_analysis.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "core/stopwatch.hpp"
#include "discrimination/detectability.hpp"
#include "milp/solver.hpp"

namespace discern::discrimination {
namespace {

/// Collects the tight rows of one model copy.
class Collector {
 public:
  Collector(WitnessAnalysis& w, int model, double tol) : w_(w), model_(model), tol_(tol) {}

  /// Row lhs <= rhs at step t.
  void row(int t, Family f, int index, bool upper, double lhs, double rhs) {
    const double slack = rhs - lhs;
    if (slack > tol_ * std::max(1.0, std::abs(rhs))) return;
    w_.tight.push_back({model_, t, f, index, upper, slack});
    ++w_.count[static_cast<int>(f)];
  }

 private:
  WitnessAnalysis& w_;
  int model_;
  double tol_;
};

bool within(const Matrix& S, const Vector& beta, const Vector& x, double tol) {
  const Vector r = S * x - beta;
  for (long i = 0; i < r.size(); ++i)
    if (r[i] > tol * std::max(1.0, std::abs(beta[i]))) return false;
  return true;
}

/// The index of the single nonzero of a row, or -1 (a box row names its state).
int boxIndex(const Eigen::Ref<const Vector>& row, bool& positive) {
  int at = -1;
  for (long k = 0; k < row.size(); ++k)
    if (row[k] != 0.0) {
      if (at >= 0) return -1;
      at = static_cast<int>(k);
      positive = row[k] > 0.0;
    }
  return at;
}

/// (19) at step t holds for region r within tol.
bool dynamicsHold(const InclusionModel& m, const StateRegion& r, const Vector& x, const Vector& next, double tol) {
  const Vector up = r.A_up * x + r.h_up + m.W.hi, lo = r.A_lo * x + r.h_lo + m.W.lo;
  for (long k = 0; k < x.size(); ++k) {
    if (next[k] - up[k] > tol * std::max(1.0, std::abs(up[k]))) return false;
    if (lo[k] - next[k] > tol * std::max(1.0, std::abs(lo[k]))) return false;
  }
  return true;
}

/// Regions, then the tight rows, of one copy's trajectory.
void analyzeCopy(const InclusionModel& m, const Matrix& x, int model, double tol, WitnessAnalysis& w) {
  Collector c(w, model, tol);
  const int T = static_cast<int>(x.rows());
  for (int t = 0; t < T; ++t) {
    const Vector xt = x.row(t).transpose();
    int region = -1;
    for (std::size_t i = 0; i < m.regions.size() && region < 0; ++i) {
      const StateRegion& r = m.regions[i];
      if (within(r.S, r.beta, xt, tol) && (t + 1 == T || dynamicsHold(m, r, xt, x.row(t + 1).transpose(), tol)))
        region = static_cast<int>(i);
    }
    w.region[model].push_back(region);
    if (region >= 0) {
      const StateRegion& r = m.regions[region];
      const Vector s = r.S * xt;
      for (long i = 0; i < s.size(); ++i) {
        bool pos = true;
        const int k = boxIndex(r.S.row(i).transpose(), pos);
        c.row(t, Family::Domain, k, pos, s[i], r.beta[i]);
      }
      if (t + 1 < T) {
        const Vector next = x.row(t + 1).transpose();
        const Vector up = r.A_up * xt + r.h_up + m.W.hi, lo = r.A_lo * xt + r.h_lo + m.W.lo;
        for (int k = 0; k < m.stateDim(); ++k) {
          const bool banded = r.A_up.row(k) != r.A_lo.row(k) || r.h_up[k] != r.h_lo[k];
          const Family f = banded ? Family::Dynamics : Family::ProcessNoise;
          c.row(t, f, k, true, next[k], up[k]);
          c.row(t, f, k, false, -next[k], -lo[k]);
        }
      }
    }
    int constraint = -1;
    for (std::size_t j = 0; j < m.constraint_regions.size() && constraint < 0; ++j) {
      const ConstraintRegion& k = m.constraint_regions[j];
      if (within(k.G, k.g, xt, tol) && within(k.B, k.b, xt, tol)) constraint = static_cast<int>(j);
    }
    w.constraint[model].push_back(constraint);
    if (constraint < 0) continue;
    const ConstraintRegion& k = m.constraint_regions[constraint];
    const Vector g = k.G * xt, b = k.B * xt;
    for (long i = 0; i < g.size(); ++i) {
      bool pos = true;
      const int s = boxIndex(k.G.row(i).transpose(), pos);
      c.row(t, Family::Domain, s, pos, g[i], k.g[i]);
    }
    for (long i = 0; i < b.size(); ++i) c.row(t, Family::ConstraintFunction, -1, i == 0, b[i], k.b[i]);
  }
}

}  // namespace

const char* toString(Family f) {
  switch (f) {
    case Family::Domain: return "domain";
    case Family::Dynamics: return "dynamics";
    case Family::ProcessNoise: return "process noise";
    case Family::ConstraintFunction: return "constraint function";
    case Family::MeasurementNoise: return "measurement noise";
  }
  return "unknown";
}

WitnessAnalysis analyzeWitness(const InclusionModel& a, const InclusionModel& b, const Matrix& xa, const Matrix& xb,
                               double tol) {
  WitnessAnalysis w;
  w.found = true;
  w.horizon = static_cast<int>(xa.rows());
  w.x = {xa, xb};
  analyzeCopy(a, xa, 0, tol, w);
  analyzeCopy(b, xb, 1, tol, w);
  Collector c(w, 0, tol);
  for (int t = 0; t < w.horizon; ++t) {
    const Vector d = a.C * xa.row(t).transpose() - b.C * xb.row(t).transpose();
    for (int k = 0; k < a.outputDim(); ++k) {
      c.row(t, Family::MeasurementNoise, k, true, d[k], b.V.hi[k] - a.V.lo[k]);
      c.row(t, Family::MeasurementNoise, k, false, -d[k], -(b.V.lo[k] - a.V.hi[k]));
    }
  }
  for (Family f : {Family::Dynamics, Family::ConstraintFunction, Family::Domain})
    if (w.count[static_cast<int>(f)] > 0) w.set_by += (w.set_by.empty() ? "" : " + ") + std::string(toString(f));
  if (w.set_by.empty()) w.set_by = "noise";
  return w;
}

WitnessAnalysis explainDetection(const InclusionModel& a, const InclusionModel& b, int T, const HorizonOptions& opt,
                                 double tol) {
  WitnessAnalysis none;
  none.horizon = T - 1;
  if (T <= 1) return none;
  HorizonOptions o = opt;
  if (o.formulation == Formulation::Auto) o.formulation = Formulation::BigM;
  SolveRecord rec;
  const core::Model model = buildDetectionMilp(a, b, T - 1, o, &rec);
  none.record = rec;
  if (rec.by_propagation) return none;
  const core::Stopwatch watch;
  const milp::Result r = milp::solve(model, horizonSolveOptions(o));
  rec.solve_seconds = watch.seconds();
  rec.status = r.status;
  rec.nodes = r.nodes;
  rec.answer = r.has_solution ? Feasibility::Feasible
                              : r.status == core::Status::Infeasible ? Feasibility::Infeasible : Feasibility::Unknown;
  none.record = rec;
  if (!r.has_solution) return none;
  auto states = [&](const InclusionModel& m, const char* prefix) {
    Matrix x(T - 1, m.stateDim());
    char name[64];  // the columns of HorizonBuilder::addCopy: <prefix>x<k>_<t>
    for (int t = 0; t < T - 1; ++t)
      for (int k = 0; k < m.stateDim(); ++k) {
        std::snprintf(name, sizeof name, "%sx%d_%d", prefix, k, t);
        x(t, k) = r.x[*model.findColumn(name)];
      }
    return x;
  };
  WitnessAnalysis w = analyzeWitness(a, b, states(a, "A"), states(b, "B"), tol);
  w.record = rec;
  return w;
}

std::string witnessCsv(const WitnessAnalysis& w, const InclusionModel& a, const InclusionModel& b) {
  std::string s = "t,model";
  for (const std::string& name : a.state_names) s += "," + name;
  s += ",state_region,constraint_region,tight\n";
  const InclusionModel* models[2] = {&a, &b};
  for (int t = 0; t < w.horizon && w.found; ++t)
    for (int m = 0; m < 2; ++m) {
      s += std::to_string(t) + "," + models[m]->name;
      char buf[32];
      for (long k = 0; k < w.x[m].cols(); ++k) {
        std::snprintf(buf, sizeof buf, ",%.17g", w.x[m](t, k));
        s += buf;
      }
      std::string tight;
      for (const TightRow& r : w.tight) {
        if (r.t != t || (r.model != m && r.family != Family::MeasurementNoise) ||
            (r.family == Family::MeasurementNoise && m != 0))
          continue;
        const std::vector<std::string>& names = r.family == Family::MeasurementNoise ? a.output_names
                                                                                     : models[m]->state_names;
        const std::string what = r.index >= 0 && r.index < static_cast<int>(names.size()) ? " " + names[r.index] : "";
        tight += (tight.empty() ? "" : "; ") + std::string(toString(r.family)) + what + (r.upper ? " up" : " lo");
      }
      s += "," + std::to_string(w.region[m][t]) + "," + std::to_string(w.constraint[m][t]) + ",\"" + tight + "\"\n";
    }
  return s;
}

}  // namespace discern::discrimination
