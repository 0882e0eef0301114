"""The core's states and loads on the shared decks equal the recorded ones (tests/ref/ref_states.npz,
made by tests/support/make_ref_states.py, which says from which core), to 1e-12 relative: a change made
for speed changes no result; only a deliberate change of results records them again."""
import numpy as np
import pytest

from tests.support.make_ref_states import OUT, cases, run

REF = np.load(OUT)
CASES = list(cases())


def rel(a, b):
    """Largest difference relative to the largest magnitude of the reference (per array)."""
    scale = np.max(np.abs(b))
    return np.max(np.abs(a - b)) / scale if scale > 0 else np.max(np.abs(a))


def test_every_recorded_run_is_run():
    assert len(CASES) * 2 == len(REF.files) and len(CASES) > 150


@pytest.mark.parametrize("case", CASES, ids=[c[0] for c in CASES])
def test_states_and_loads_equal_the_recorded(case):
    name, model, t, u, method, interp, sps = case
    res = run(model, t, u, method, interp, sps)
    x_ref, y_ref = REF[name + "|x"], REF[name + "|y"]
    y = np.stack([getattr(res, f) for f in ("force_p", "moment_p", "force_t", "inerter_force")], axis=1)
    assert res.x.shape == x_ref.shape
    assert rel(res.x, x_ref) <= 1e-12
    assert rel(y, y_ref) <= 1e-12
