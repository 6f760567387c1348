"""discern.solve on Netlib LPs: the reference optima of netlib/OPTIMA.txt, the duals and reduced
costs checked by strong duality (computed here with numpy, independently of the solver and its
checker), and scipy.optimize.linprog (HiGHS) on the same arrays."""

import numpy as np
import pytest
import scipy.optimize
import scipy.sparse

import discern
from conftest import data_set, netlib_optima

PROBLEMS = ["afiro", "sc50a", "adlittle", "blend", "sc105"]


def strong_duality_gap(model, r):
    """Checks c = A^T y + d, the signs of y and d against the bounds (complementary slackness),
    primal feasibility, and returns |P - D| / (1 + |P|) with the dual objective
    D = sum_i y_i (rl_i or ru_i by the sign of y_i) + sum_j d_j (l_j or u_j by the sign of d_j) + c0,
    all in minimisation form (a maximisation's c, y, d negated)."""
    sigma = -1.0 if model.sense == "max" else 1.0
    A = model.A
    c, y, d, x = sigma * model.c, sigma * r.duals, sigma * r.reduced_costs, r.x
    rl, ru, l, u = model.row_lower, model.row_upper, model.col_lower, model.col_upper
    residual = c - A.T @ y - d
    assert np.max(np.abs(residual)) <= 1e-9 * (1 + np.max(np.abs(c)) + np.max(np.abs(A).T @ np.abs(y)))
    ax = A @ x
    tol = 1e-6
    assert np.all(x >= l - tol * (1 + np.abs(l))) and np.all(x <= u + tol * (1 + np.abs(u)))
    assert np.all(ax >= rl - tol * (1 + np.abs(rl))) and np.all(ax <= ru + tol * (1 + np.abs(ru)))
    small = 1e-9 * (1 + np.max(np.abs(c)))
    row_bound = np.where(y > 0, rl, ru)
    col_bound = np.where(d > 0, l, u)
    used_y, used_d = np.abs(y) > small, np.abs(d) > small
    # A nonzero multiplier needs the bound its sign selects (dual feasibility).
    assert np.all(np.isfinite(row_bound[used_y])) and np.all(np.isfinite(col_bound[used_d]))
    D = np.sum(y[used_y] * row_bound[used_y]) + np.sum(d[used_d] * col_bound[used_d]) + sigma * model.objective_constant
    P = sigma * model.objective_value(x)
    assert P == pytest.approx(sigma * r.objective, rel=1e-12, abs=1e-12)
    return abs(P - D) / (1 + abs(P))


def linprog_optimum(model):
    """min c^T x + c0 over the same arrays with scipy.optimize.linprog (HiGHS)."""
    A = scipy.sparse.csr_matrix(model.A)
    rl, ru = model.row_lower, model.row_upper
    eq = rl == ru
    up = ~eq & np.isfinite(ru)
    lo = ~eq & np.isfinite(rl)
    A_ub = scipy.sparse.vstack([A[up], -A[lo]])
    b_ub = np.concatenate([ru[up], -rl[lo]])
    bounds = [(None if np.isinf(a) else a, None if np.isinf(b) else b) for a, b in zip(model.col_lower, model.col_upper)]
    sigma = -1.0 if model.sense == "max" else 1.0
    res = scipy.optimize.linprog(sigma * model.c, A_ub=A_ub, b_ub=b_ub, A_eq=A[eq], b_eq=rl[eq], bounds=bounds,
                                 method="highs")
    assert res.status == 0, res.message
    return sigma * res.fun + model.objective_constant


@pytest.mark.parametrize("name", PROBLEMS)
def test_netlib_reference_duality_and_linprog(name):
    path = data_set("netlib") / f"{name}.mps.gz"
    reference = netlib_optima()[name]
    model = discern.read_model(path)
    r = discern.solve(path, verify=True)
    assert r.status == "optimal" and r.verified, r.verification
    expected = reference + model.objective_constant
    assert abs(r.objective - expected) <= 1e-8 * (1 + abs(expected))
    assert strong_duality_gap(model, r) <= 1e-9
    assert abs(r.objective - linprog_optimum(model)) <= 1e-7 * (1 + abs(expected))


@pytest.mark.parametrize("name", ["afiro", "sc50a"])
def test_from_arrays_rebuilds_the_model(name):
    """The arrays of a read model, given back to Model.from_arrays (scipy.sparse and dense A, and
    the maximisation of -c), solve to the same optimum."""
    model = discern.read_model(data_set("netlib") / f"{name}.mps.gz")
    optimum = discern.solve(model).objective - model.objective_constant
    for A in (model.A, model.A_dense()):
        again = discern.Model.from_arrays(model.c, A, model.row_lower, model.row_upper, model.col_lower, model.col_upper)
        assert again.num_nonzeros == model.num_nonzeros
        r = discern.solve(again, verify=True)
        assert r.verified and r.objective == pytest.approx(optimum, rel=1e-9)
    flipped = discern.Model.from_arrays(-model.c, model.A, model.row_lower, model.row_upper, model.col_lower,
                                        model.col_upper, sense="max")
    r = discern.solve(flipped, verify=True)
    assert r.verified and r.objective == pytest.approx(-optimum, rel=1e-9)
    assert strong_duality_gap(flipped, r) <= 1e-9


def test_afiro_options_agree():
    """Every simplex variant of the command line reaches the same optimum."""
    path = data_set("netlib") / "afiro.mps.gz"
    reference = netlib_optima()["afiro"]
    variants = [dict(), dict(presolve=False, scale=False), dict(algorithm="primal"), dict(pricing="devex"),
                dict(pricing="dantzig", basis_update="product-form"), dict(superbasic_start=False)]
    for options in variants:
        r = discern.solve(path, verify=True, **options)
        assert r.verified, (options, r.verification)
        assert abs(r.objective - reference) <= 1e-8 * (1 + abs(reference)), options
