"""The teaching hooks: the on_iteration callback (its objective path ends at the optimum, one
call per iteration, entering and leaving variables that replay into the final basis) and
LpSolver's basis, B^-1 rows and tableau rows, checked against numpy."""

import os
import signal
import time

import numpy as np
import pytest

import discern


def random_lp(seed, m=25, n=40):
    """min c^T x, b_lo <= A x <= b_up, 0 <= x <= u: feasible (x0 inside) and bounded."""
    rng = np.random.default_rng(seed)
    A = np.round(rng.uniform(-1, 1, (m, n)) * (rng.uniform(size=(m, n)) < 0.4), 3)
    x0 = rng.uniform(0, 1, n)
    activity = A @ x0
    lower = activity - rng.uniform(0.1, 1.0, m)
    upper = np.where(rng.uniform(size=m) < 0.3, lower, activity + rng.uniform(0.1, 1.0, m))
    lower = np.minimum(lower, activity)
    upper = np.maximum(upper, activity)
    c = np.round(rng.uniform(-1, 1, n), 3)
    return discern.Model.from_arrays(c, A, lower, upper, 0.0, 2.0)


@pytest.mark.parametrize("seed", [1, 2, 3])
@pytest.mark.parametrize("perturb", [False, True])
def test_objective_path_ends_at_the_optimum(seed, perturb):
    model = random_lp(seed)
    path = []
    r = discern.solve(model, on_iteration=path.append, perturb_costs=perturb, verify=True)
    assert r.status == "optimal" and r.verified
    assert len(path) == r.iterations > 0                      # one call per iteration
    assert [p.iteration for p in path] == list(range(1, r.iterations + 1))
    tol = 1e-9 if not perturb else 1e-5
    assert path[-1].objective == pytest.approx(r.objective, rel=tol, abs=tol)
    assert path[-1].primal_infeasibility <= 1e-7
    dual = [p.objective for p in path if p.method == "dual_phase2"]
    assert all(b >= a - 1e-7 * (1 + abs(a)) for a, b in zip(dual, dual[1:]))  # the dual objective rises


def test_maximisation_reports_its_own_sense():
    model = random_lp(4)
    flipped = discern.Model.from_arrays(-model.c, model.A, model.row_lower, model.row_upper, model.col_lower,
                                        model.col_upper, sense="max")
    path = []
    r = discern.solve(flipped, on_iteration=path.append, perturb_costs=False)
    assert r.objective == pytest.approx(-discern.solve(model).objective, rel=1e-9)
    assert path[-1].objective == pytest.approx(r.objective, rel=1e-9)


@pytest.mark.parametrize("seed", [1, 2])
def test_entering_and_leaving_replay_into_the_final_basis(seed):
    """From the slack basis (the logicals n..n+m-1 basic), each pivot swaps leaving for entering;
    bound flips (leaving -1) keep the basis. With the presolve off the variables are the model's."""
    model = random_lp(seed)
    path = []
    solver = discern.LpSolver(model, presolve=False, superbasic_start=False, on_iteration=path.append)
    r = solver.solve()
    assert r.status == "optimal"
    n, m = model.num_columns, model.num_rows
    basic = set(range(n, n + m))
    for p in path:
        if p.leaving < 0:
            continue
        assert p.entering not in basic and p.leaving in basic
        basic.remove(p.leaving)
        basic.add(p.entering)
    assert sorted(basic) == solver.basis()["basic"].tolist()


@pytest.mark.parametrize("seed", [1, 2, 3])
def test_binv_rows_and_the_duals(seed):
    model = random_lp(seed)
    solver = discern.LpSolver(model, presolve=False)
    r = solver.solve()
    n, m = model.num_columns, model.num_rows
    basis = solver.basis()
    basic = basis["basic"]
    assert len(basic) == m
    assert [j for j in range(n) if basis["columns"][j] == "basic"] + \
           [n + i for i in range(m) if basis["rows"][i] == "basic"] == basic.tolist()
    full = np.hstack([model.A_dense(), np.eye(m)])  # [A I], the logical s = -A x
    B = full[:, basic]
    binv = np.array([solver.binv_row(k) for k in range(m)])
    assert np.allclose(binv @ B, np.eye(m), atol=1e-9)
    tableau = np.array([solver.tableau_row(k) for k in range(m)])
    assert np.allclose(tableau, np.linalg.solve(B, full), atol=1e-8)
    # y = B^-T c_B, and the reduced costs d = c - A^T y of lp_result.hpp.
    c_B = np.r_[model.c, np.zeros(m)][basic]
    y = binv.T @ c_B
    assert np.allclose(y, r.duals, atol=1e-9)
    assert np.allclose(model.c - model.A_dense().T @ y, r.reduced_costs, atol=1e-9)


def test_warm_start_after_a_bound_change():
    model = random_lp(5)
    solver = discern.LpSolver(model)
    first = solver.solve()
    j = int(np.argmax(first.x))
    solver.set_column_bounds(j, 0.0, first.x[j] / 2)
    warm = solver.solve(verify=True)
    upper = model.col_upper.copy()
    upper[j] = first.x[j] / 2
    changed = discern.Model.from_arrays(model.c, model.A, model.row_lower, model.row_upper, model.col_lower, upper)
    cold = discern.solve(changed)
    assert warm.verified and warm.objective == pytest.approx(cold.objective, rel=1e-9, abs=1e-9)
    assert solver.model.col_upper[j] == upper[j]
    solver.set_cost(j, -10.0)
    assert solver.solve(verify=True).verified


def test_callback_stops_or_raises():
    model = random_lp(6, m=60, n=90)
    full = discern.solve(model, presolve=False)
    assert full.iterations > 40

    def stop_at_3(info):
        return info.iteration < 3

    r = discern.solve(model, presolve=False, on_iteration=stop_at_3)
    assert r.status == "interrupted" and 3 <= r.iterations < full.iterations

    def fail(info):
        raise ValueError("from the callback")

    with pytest.raises(ValueError, match="from the callback") as error:
        discern.solve(model, presolve=False, on_iteration=fail)
    assert error.value.result.status == "interrupted"


def test_sigint_during_an_lp_solve():
    """A SIGINT stops the solve at its next check; KeyboardInterrupt carries the result."""
    model = random_lp(6, m=60, n=90)
    full = discern.solve(model, presolve=False)

    def interrupt_once(info):
        if info.iteration == 2:
            os.kill(os.getpid(), signal.SIGINT)
            time.sleep(0.1)  # the main thread, waiting, sees the signal meanwhile

    with pytest.raises(KeyboardInterrupt) as error:
        discern.solve(model, presolve=False, on_iteration=interrupt_once)
    assert error.value.result.status == "interrupted"
    assert error.value.result.iterations < full.iterations
    assert discern.solve(model).status == "optimal"  # Python's own SIGINT handling is left in place
