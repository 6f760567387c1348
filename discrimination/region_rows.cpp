#include "discrimination/region_rows.hpp"

namespace discern::discrimination {

ModelRows regionRows(const InclusionModel& m) {
  const int n = m.stateDim();
  const Matrix I = Matrix::Identity(n, n);
  ModelRows rows;
  for (const StateRegion& r : m.regions) {
    const long k = r.S.rows();
    RowSet t;
    t.A = Matrix::Zero(k + 2 * n, 2 * n);
    t.b.resize(k + 2 * n);
    t.A.block(0, 0, k, n) = r.S;
    t.b.head(k) = r.beta;
    t.A.block(k, 0, n, n) = -r.A_up;
    t.A.block(k, n, n, n) = I;
    t.b.segment(k, n) = r.h_up + m.W.hi;
    t.A.block(k + n, 0, n, n) = r.A_lo;
    t.A.block(k + n, n, n, n) = -I;
    t.b.segment(k + n, n) = -(r.h_lo + m.W.lo);
    rows.transition.push_back(std::move(t));
    rows.last.push_back(RowSet{r.S, r.beta});
  }
  for (const ConstraintRegion& r : m.constraint_regions) {
    RowSet c;
    c.A.resize(r.G.rows() + r.B.rows(), n);
    c.A << r.G, r.B;
    c.b.resize(r.g.size() + r.b.size());
    c.b << r.g, r.b;
    rows.constraint.push_back(std::move(c));
  }
  return rows;
}

}  // namespace discern::discrimination
