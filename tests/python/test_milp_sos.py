"""discern.solve on MILPs with SOS-1 sets and integer columns, against a brute force: every
choice of the nonzero member of each set and every integer assignment, the rest an LP solved
by scipy.optimize.linprog."""

import itertools

import numpy as np
import pytest
import scipy.optimize

import discern


def random_sos_milp(seed):
    """6 continuous columns in [0, u] forming two SOS-1 sets of three, 2 integer columns in
    {0, 1, 2}; 3 rows: a covering row and two random rows with mixed signs."""
    rng = np.random.default_rng(seed)
    n_cont, n_int = 6, 2
    n = n_cont + n_int
    c = np.round(rng.uniform(-3, 3, n), 2)
    A = np.vstack([np.r_[np.ones(n_cont), np.ones(n_int)], np.round(rng.uniform(-2, 3, (2, n)), 2)])
    row_lower = np.array([1.5, -np.inf, -np.inf])
    row_upper = np.array([np.inf, 4.0, 5.0])
    col_upper = np.r_[np.round(rng.uniform(1, 3, n_cont), 2), np.full(n_int, 2.0)]
    integrality = np.r_[np.zeros(n_cont), np.ones(n_int)]
    sets = [[0, 1, 2], [3, 4, 5]]
    return c, A, row_lower, row_upper, col_upper, integrality, sets


def brute_force(c, A, row_lower, row_upper, col_upper, integrality, sets):
    n = len(c)
    integers = np.flatnonzero(integrality)
    best = np.inf
    choices = [[None] + s for s in sets]
    for active in itertools.product(*choices):
        for values in itertools.product(range(3), repeat=len(integers)):
            upper = col_upper.copy()
            lower = np.zeros(n)
            for s, keep in zip(sets, active):
                for j in s:
                    if j != keep:
                        upper[j] = 0.0
            lower[integers] = upper[integers] = values
            up = np.isfinite(row_upper)
            lo = np.isfinite(row_lower)
            res = scipy.optimize.linprog(c, A_ub=np.vstack([A[up], -A[lo]]),
                                         b_ub=np.r_[row_upper[up], -row_lower[lo]],
                                         bounds=list(zip(lower, upper)), method="highs")
            if res.status == 0:
                best = min(best, res.fun)
    return best


@pytest.mark.parametrize("seed", [1, 2, 3, 4])
def test_sos1_milp_matches_brute_force(seed):
    c, A, rl, ru, cu, integrality, sets = random_sos_milp(seed)
    model = discern.Model.from_arrays(c, A, rl, ru, 0.0, cu, integrality=integrality, sos1=sets)
    assert model.is_mip and len(model.sos) == 2
    expected = brute_force(c, A, rl, ru, cu, integrality, sets)
    r = discern.solve(model, verify=True, log_level="quiet")
    if np.isinf(expected):
        assert r.status == "infeasible"
        return
    assert r.status == "optimal" and r.verified, r.verification
    assert r.objective == pytest.approx(expected, abs=1e-6)
    x = r.x
    for s in sets:
        assert np.count_nonzero(np.abs(x[s]) > 1e-9) <= 1
    assert np.allclose(x[integrality == 1], np.round(x[integrality == 1]), atol=1e-6)
    assert np.allclose(r.row_activity, A @ x)
    assert r.bound <= r.objective + 1e-6 * max(1, abs(r.objective))


def test_sos1_sets_given_with_weights_and_by_dict():
    """The three ways of giving a set (columns; (columns, weights); a dict) build the same model."""
    c, A, rl, ru, cu, integrality, sets = random_sos_milp(5)
    variants = [sets, [(s, [1.0, 2.0, 3.0]) for s in sets],
                [{"columns": s, "weights": [3, 5, 7], "name": f"set{k}"} for k, s in enumerate(sets)]]
    objectives = []
    for given in variants:
        model = discern.Model.from_arrays(c, A, rl, ru, 0.0, cu, integrality=integrality, sos1=given)
        assert [list(s["columns"]) for s in model.sos] == sets
        objectives.append(discern.solve(model, log_level="quiet").objective)
    assert objectives[0] == pytest.approx(objectives[1]) and objectives[0] == pytest.approx(objectives[2])


def test_milp_limits_and_feasibility_mode():
    """node_limit stops the tree (status node_limit, the incumbent still checked); feasibility
    stops at the first verified point."""
    c, A, rl, ru, cu, integrality, sets = random_sos_milp(1)
    model = discern.Model.from_arrays(c, A, rl, ru, 0.0, cu, integrality=integrality, sos1=sets)
    r = discern.solve(model, feasibility=True, verify=True, log_level="quiet")
    assert r.status in ("feasible", "optimal") and r.verified
    r = discern.solve(model, node_limit=0, verify=True, log_level="quiet")
    assert r.status in ("node_limit", "optimal")
    if r.x is not None:
        assert r.verified
