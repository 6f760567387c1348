// Prop. 1 against LibLip (liblip-dev), which computes the same cones: with eps = 0,
// LipIntValue = (H_up + H_lo) / 2 for the 2-norm and LipIntInfValue for the inf-norm
// (LibLip's documentation of its interpolation functions). Active only when the test is built with
// DISCERN_HAVE_LIBLIP and linked against /usr/lib/lip/liblip.a; otherwise it reports a skip.
#include <catch2/catch.hpp>

#if defined(DISCERN_HAVE_LIBLIP) && __has_include(<lip/liblip.h>)
#include <lip/liblip.h>

#include <cstdlib>
#include <random>

#include "abstraction/data_driven_bounds.hpp"

// Debian's liblip references the removed GLPK glp_lpx_* API from routines not used here.
extern "C" {
void glp_lpx_add_cols() { std::abort(); }
void glp_lpx_add_rows() { std::abort(); }
void glp_lpx_create_prob() { std::abort(); }
void glp_lpx_delete_prob() { std::abort(); }
void glp_lpx_get_obj_val() { std::abort(); }
void glp_lpx_get_row_dual() { std::abort(); }
void glp_lpx_load_matrix() { std::abort(); }
void glp_lpx_set_col_bnds() { std::abort(); }
void glp_lpx_set_int_parm() { std::abort(); }
void glp_lpx_set_obj_coef() { std::abort(); }
void glp_lpx_set_obj_dir() { std::abort(); }
void glp_lpx_set_row_bnds() { std::abort(); }
void glp_lpx_simplex() { std::abort(); }
void glp_lpx_warm_up() { std::abort(); }
}

using namespace discern::abstraction;

TEST_CASE("Prop. 1 midpoint equals LibLip's interpolant (2- and inf-norm, eps = 0)", "[abstraction][liblip]") {
  std::mt19937_64 rng(8);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int n : {1, 2, 3}) {
    int N = 300;
    SampleSet s(n);
    std::vector<double> xd, y, q(n);
    for (int j = 0; j < N; ++j) {
      double f = 0.0;
      for (int k = 0; k < n; ++k) {
        q[k] = u(rng);
        f += std::sin(3.0 * q[k]);
        xd.push_back(q[k]);
      }
      s.add(q, f);
      y.push_back(f);
    }
    double L = 3.0 * n;  // >= the Lipschitz constant of the data in both norms
    for (Norm norm : {Norm::Two, Norm::Inf}) {
      const DataDrivenBounds b(s, norm, L);
      for (int i = 0; i < 200; ++i) {
        for (auto& v : q) v = 1.2 * u(rng) - 0.1;
        int dim = n;
        const double lip = norm == Norm::Two ? LipIntValue(&dim, &N, q.data(), xd.data(), y.data(), &L, nullptr)
                                             : LipIntInfValue(&dim, &N, q.data(), xd.data(), y.data(), &L, nullptr);
        const double mid = 0.5 * (b.upper(q.data()) + b.lower(q.data()));
        CHECK(mid == Approx(lip).margin(1e-12));
      }
    }
  }
}
#else
TEST_CASE("LibLip oracle not built", "[abstraction][liblip]") {
  WARN("built without DISCERN_HAVE_LIBLIP: the LibLip comparison is skipped");
  SUCCEED();
}
#endif
