"""The causes of the surrogate's differences: the damping what-if on the shipped identified data."""
import math

import pytest

from stc_tmdi.openfast_study import surrogate_causes as causes
from stc_tmdi.structure import identified as ident, study
from stc_tmdi.structure.devices import TABLE2


@pytest.fixture(scope="module")
def parked_ss():
    structure, data = study.iea15(), ident.load()
    measured = data.modes["6.1"]["ss"]["zeta"]
    zetas = (measured, 0.03, 0.01)
    rows = causes.damping_what_if(structure, data, "6.1", "ss", zetas, ["tmd", "tmdi:0.4"])
    return {(r["zeta"], r["device"]): r for r in rows}, zetas, structure, data


def test_what_if_at_the_measured_damping_is_the_surrogate_on_openfast_loads(parked_ss):
    by, zetas, structure, data = parked_ss
    from stc_tmdi.structure import devices as dev
    rows = study.summarise(study.run(structure, dev.parse(["none", "tmd"], structure), ["6.1"],
                                     data.seeds("6.1"), identified=data))
    tmd = next(r for r in rows if r["device"] == "tmd")
    assert by[(zetas[0], "tmd")]["red_std"] == pytest.approx(tmd["red_std_ss"], abs=1e-9)
    assert by[(zetas[0], "tmd")]["stroke"] == pytest.approx(tmd["stroke_ss"], abs=1e-12)


def test_a_tmd_does_more_and_strokes_more_on_a_less_damped_mode(parked_ss):
    """Warburton's and Connor's result for a tuned TMD on a mode under broadband load: it acts as
    an added damping ratio of about sqrt(mu / 2) / 2 (3.5 % for mu = 1 %), so the less damped the
    mode, the larger its reduction and the TMD's stroke; on a mode damped far beyond that (20 %)
    it does little (Connor: 1 - sqrt(0.20 / 0.235) = 8 %)."""
    by, zetas, structure, data = parked_ss
    for device in ("tmd", "tmdi:0.4"):
        red = [by[(z, device)]["red_std"] for z in zetas]
        stroke = [by[(z, device)]["stroke"] for z in zetas]
        assert red == sorted(red) and stroke == sorted(stroke), device
    heavy = causes.damping_what_if(structure, data, "6.1", "ss", (0.20,), ["tmd"])
    mu = TABLE2["tmd"][0]
    assert heavy[0]["red_std"] < 100 * (1 - math.sqrt(0.20 / (0.20 + 0.5 * math.sqrt(mu / 2)))) + 5.0


def test_what_if_table_marks_the_measured_damping(parked_ss):
    by, zetas, *_ = parked_ss
    text = causes.what_if_markdown(list(by.values()), zetas[0])
    assert text.count("(OpenFAST's)") == 2 and "| 6.1 | SS | 3.00 % | tmd |" in text


@pytest.mark.parametrize("zeta", [float("nan"), -0.01, 1.0])
def test_what_if_refuses_a_damping_ratio_no_mode_can_have(zeta):
    from stc_tmdi.errors import StcError
    with pytest.raises(StcError, match="finite, >= 0 and < 1"):
        causes.damping_what_if(study.iea15(), ident.load(), "6.1", "ss", (0.01, zeta), ["tmd"])
