"""Table 2 of the paper (optimal TMD(I) stiffness and damping), with every tolerance accounted for.

Inputs of Section 4.2: M = 3222 Mg, f1 = 0.179 Hz (Table 1), xi_1 = 1 %, mu, beta per row.  The
mode-shape value phi_1(chi = 0.8 H) is not printed; PHI = 0.625 is inferred from the table
itself (test_phi_is_pinned_by_the_table shows how tightly).  The TMD row does not depend on phi.

Where the tolerances come from:
- the printed digits: Table 2 gives k and c to 0.01 kN/m and kNs/m (0.1 and 0.01 for the TMD),
  i.e. +-0.5 unit of the last digit from rounding alone;
- PHI itself is known to three digits only, which moves the pattern-search result by up to about
  one more half unit; hence the "one unit of the last printed digit" of the first test;
- the paper's pattern search (Section 4.2) stops when the objective changes by less than 1e-2
  between iterations, so its numbers are a stopped iterate, not the exact H2 optimum: against the
  exact optimum the check is on the objective.  The paper promises 1e-2; its points are in fact
  within 8e-6 of the optimum (measured), and with phi off by 0.01 they would be 1.5e-4 to 4e-4
  away, so the bound 5e-5 holds the measured gap with a margin of 6 and fails for a wrong phi.
"""
import numpy as np
import pytest

import stc_tmdi as st

M, F1, ZETA1, PHI = 3222e3, 0.179, 0.01, 0.625
W1 = 2 * np.pi * F1
# Table 2: (mu, beta, k_opt kN/m, c_opt kNs/m, last printed unit of k, of c)
TABLE2 = [(0.01, 0.0, 40.1, 3.59, 0.1, 0.01), (1e-4, 0.05, 201.86, 15.09, 0.01, 0.01),
          (1e-4, 0.10, 399.04, 42.33, 0.01, 0.01), (1e-4, 0.20, 781.63, 117.84, 0.01, 0.01),
          (1e-4, 0.30, 1148.44, 212.86, 0.01, 0.01), (1e-4, 0.40, 1499.68, 322.58, 0.01, 0.01)]
OPTIMALITY = 5e-5                      # relative excess of the objective at the table's point (above)


def tune(mu, beta, phi=PHI, **kw):
    return st.tuning.tune(mu=mu, beta=beta, phi=phi, zeta1=ZETA1, mass=M, f1=F1, **kw)


def table_point(mu, beta, k_tab, c_tab):
    """(nu, xi_d) of a Table 2 row by Eq. 28, from its k and c (kN/m, kNs/m)."""
    mb = (mu + beta) * M
    k, c = k_tab * 1e3, c_tab * 1e3
    return np.sqrt(k / mb) / W1, c / (2 * np.sqrt(mb * k))


@pytest.mark.parametrize("row", [0, 2, 3, 4, 5])
def test_pattern_search_gives_the_printed_digits(row):
    """The paper's algorithm (a 21-point pattern search, 1e-2 stop) lands on Table 2 to within one
    unit of its last printed digit (measured: at most 0.9 unit)."""
    mu, beta, k_tab, c_tab, dk, dc = TABLE2[row]
    r = tune(mu, beta, method="pattern")
    assert r.converged and r.on_bound == () and r.search.n_iter >= 2
    assert abs(r.k / 1e3 - k_tab) <= dk and abs(r.c / 1e3 - c_tab) <= dc
    assert r.quad_check["rel_change_cut"] < 1e-5 and r.quad_check["rel_change_grid"] < 1e-8
    best = [h["best"][1] for h in r.search.history]     # each iteration no worse than the last
    assert all(b2 <= b1 for b1, b2 in zip(best, best[1:]))


def test_the_row_the_pattern_search_does_not_repeat_to_its_digits():
    """beta = 5 %: k within 0.1 % and c within 0.5 % (measured 0.06 % and 0.46 %), not to the digit:
    reported as it is (the paper's search may have stopped one iteration earlier there); the
    objective test below holds it to OPTIMALITY like the others."""
    mu, beta, k_tab, c_tab, _, _ = TABLE2[1]
    r = tune(mu, beta, method="pattern")
    assert r.k / 1e3 == pytest.approx(k_tab, rel=1e-3) and r.c / 1e3 == pytest.approx(c_tab, rel=5e-3)


@pytest.mark.parametrize("mu, beta, k_tab, c_tab, dk, dc", TABLE2)
def test_table_is_optimal_to_the_papers_stopping_tolerance(mu, beta, k_tab, c_tab, dk, dc):
    """The exact H2 optimum is no worse than the table's point, and the table's point is within
    OPTIMALITY of it (module docstring); Eq. 28 maps the optimum to k and c both ways."""
    r = tune(mu, beta)
    assert r.on_bound == () and r.converged
    a_table = st.tuning.objective(*table_point(mu, beta, k_tab, c_tab), mu=mu, beta=beta, phi=PHI, zeta1=ZETA1)
    assert r.objective <= a_table <= r.objective * (1 + OPTIMALITY)
    # the flat optimum lets k and c of a near-optimal point wander more than its objective: the
    # exact optimum is 0.09 % (k) and 0.47 % (c) from the table at most (beta = 30 %, 5 %)
    assert r.k / 1e3 == pytest.approx(k_tab, rel=2e-3) and r.c / 1e3 == pytest.approx(c_tab, rel=1e-2)
    assert r.k == pytest.approx(r.nu ** 2 * W1 ** 2 * (r.m + r.b), rel=1e-12)
    assert r.c == pytest.approx(2 * r.xi_d * np.sqrt(r.k * (r.m + r.b)), rel=1e-12)


def test_phi_is_pinned_by_the_table():
    """PHI is fitted, so the test above must be able to fail for a wrong one: c_opt moves by about
    2.6 % per 0.01 of phi, so phi = 0.615 or 0.635 misses the printed c of every TMDI row by more
    than ten units of its last digit."""
    for phi in (PHI - 0.01, PHI + 0.01):
        for mu, beta, k_tab, c_tab, dk, dc in TABLE2[1:]:
            assert abs(tune(mu, beta, phi=phi, method="pattern").c / 1e3 - c_tab) > 10 * dc, (phi, beta)
