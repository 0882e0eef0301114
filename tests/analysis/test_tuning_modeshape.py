"""Mode shapes for the tuning: ElastoDyn tower coefficients, tables, Eq. 26, and chi optimisation."""
import os
import re
import shutil
import warnings

import numpy as np
import pytest

from stc_tmdi.analysis import modeshape as MS
from stc_tmdi.analysis import tuning as T
from stc_tmdi.errors import DeckError, StcError, StcWarning

from tests.support.helpers import DATA

HERE = os.path.dirname(os.path.abspath(__file__))
DECKS = str(DATA / "rosco-iea15")
ED = os.path.join(DECKS, "IEA-15-240-RWT-Monopile_ElastoDyn.dat")
TWR = os.path.join(DECKS, "IEA-15-240-RWT-Monopile_ElastoDyn_tower.dat")


def _coeffs_by_hand(path, stem):
    # an independent read: the five numbers before 'TwFAM1Sh(2)'..'(6)'
    text = open(path).read()
    return [float(re.search(rf"^\s*(\S+)\s+{re.escape(stem)}\({i}\)", text, re.M).group(1)) for i in range(2, 7)]


def _value_by_hand(path, name):
    return float(re.search(rf"^\s*(\S+)\s+{name}\b", open(path).read(), re.M).group(1))


def test_elastodyn_main_file_follows_twrfile_and_gives_heights():
    s = MS.load(ED)                                   # TwrFile's folder does not exist: same-folder fallback
    assert s.base == _value_by_hand(ED, "TowerBsHt") and s.top == _value_by_hand(ED, "TowerHt")
    c = _coeffs_by_hand(TWR, "TwFAM1Sh")
    for x in (0.0, 0.3, 0.8, 1.0):
        z = s.base + x * (s.top - s.base)
        expect = sum(ci * x ** (i + 2) for i, ci in enumerate(c)) / sum(c)
        assert s(z) == pytest.approx(expect, rel=1e-12, abs=1e-15)
    assert s(s.top) == pytest.approx(1.0) and s(s.base) == 0.0
    z, p = s.sample(50)
    assert np.all(np.diff(p) > 0)                     # a first mode rises monotonically


def test_two_files_any_order_and_modes():
    a = MS.load([ED, TWR], mode="SS1")
    b = MS.load([TWR, ED], mode="ss1")
    c = _coeffs_by_hand(TWR, "TwSSM1Sh")
    assert a(100.0) == b(100.0)
    x = (100.0 - a.base) / (a.top - a.base)
    assert a(100.0) == pytest.approx(sum(ci * x ** (i + 2) for i, ci in enumerate(c)) / sum(c), rel=1e-12)
    fa1, fa2 = MS.load(ED, mode="FA1").sample(40)[1], MS.load(ED, mode="FA2").sample(40)[1]
    assert MS.mac(fa1, a.sample(40)[1]) > 0.999      # Eq. 26: FA1 and SS1 practically the same (Table 1)
    assert MS.mac(fa1, fa2) < 0.99                    # but not the second mode
    with pytest.raises(StcError, match="mode"):
        MS.load(ED, mode="FA3")


def test_tower_file_alone_uses_height_fraction():
    s = MS.load(TWR)
    assert (s.base, s.top) == (0.0, 1.0)
    assert s(0.8) == pytest.approx(MS.load(ED).fraction(0.8), rel=1e-12)


def test_table_interpolates_and_normalises(tmp_path):
    ref = MS.load(ED)
    z, p = ref.sample(21)
    path = tmp_path / "shape.csv"
    path.write_text("# height (m), shape (-)\nheight,shape\n" +
                    "\n".join(f"{zi}, {2.5 * pi}" for zi, pi in zip(z[::-1], p[::-1])) + "\n")
    t = MS.load(str(path))                            # unsorted, scaled by 2.5, with headers
    assert t(t.top) == pytest.approx(1.0)
    zz = np.linspace(z[0], z[-1], 97)
    assert np.max(np.abs(t(zz) - ref(zz))) < 2e-3
    assert np.all(np.abs(t(z) - p) < 1e-12)           # it passes through the stations


def test_mode_shape_errors(tmp_path):
    s = MS.load(ED)
    with pytest.raises(StcError, match="outside"):
        s(s.top + 1.0)
    with pytest.raises(StcError, match="repeated"):
        MS.from_table([0, 1, 1], [0, 0.5, 1])
    with pytest.raises(StcError, match="zero at the highest"):
        MS.from_table([0, 1], [0.5, 0.0])
    with pytest.raises(StcError, match="two"):
        MS.from_table([1.0], [1.0])
    bad = tmp_path / "tower.dat"
    text = open(TWR).read().replace("TwFAM1Sh(4)", "TwFAM1Sh(9)")
    bad.write_text(text)
    with pytest.raises(DeckError) as err:
        MS.read_elastodyn_tower(str(bad))
    assert err.value.field == "TwFAM1Sh(4)"
    bad.write_text(open(TWR).read().replace("0.14367497067740218 ", "zero.14 "))
    with pytest.raises(DeckError) as err:
        MS.read_elastodyn_tower(str(bad))
    assert err.value.field == "TwFAM1Sh(3)" and err.value.line is not None
    with pytest.raises(DeckError, match="no such file"):
        MS.load(str(tmp_path / "missing.dat"))
    lone = tmp_path / "ed.dat"                        # a main file whose tower file is nowhere
    lone.write_text(open(ED).read())
    with pytest.raises(DeckError) as err:
        MS.load(str(lone))
    assert err.value.field == "TwrFile"
    shutil.copy(TWR, tmp_path / os.path.basename(TWR))
    assert MS.load(str(lone)).top == _value_by_hand(ED, "TowerHt")   # once it is next to it


def test_chi_optimisation_reports_the_location():
    s = MS.load(ED)
    with pytest.warns(StcWarning, match="chi lower"):
        r = T.tune_location(mu=1e-4, beta=0.1, mode_shape=s, mass=3222e3, f1=0.179)
    # the first mode is smallest at the tower base: the best T is as low as allowed
    assert r.chi == pytest.approx(s.base) and r.span == pytest.approx(s.top - s.base)
    assert r.phi == pytest.approx(s(r.chi), abs=1e-12)
    for chi in (s.base + 10.0, 100.0, 130.0):
        assert r.objective < T.tune(mu=1e-4, beta=0.1, phi=s(chi)).objective
    lo = 110.0
    with pytest.warns(StcWarning):
        r2 = T.tune_location(mu=1e-4, beta=0.1, mode_shape=s, chi_bounds=(lo, s.top))
    assert r2.chi == pytest.approx(lo) and "chi lower" in r2.on_bound
    assert r2.objective > r.objective


def test_chi_optimisation_finds_an_interior_optimum():
    # a table shape with its minimum |phi| inside the range: the optimum chi is interior
    z = np.linspace(0.0, 100.0, 41)
    shape = MS.from_table(z, 0.3 + 0.7 * ((z - 40.0) / 60.0) ** 2)
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        r = T.tune_location(mu=1e-4, beta=0.1, mode_shape=shape, xtol=1e-5)
    assert r.on_bound == ()
    assert r.chi == pytest.approx(40.0, abs=0.05)
    with pytest.raises(StcError, match="chi bounds"):
        T.tune_location(mu=1e-4, beta=0.1, mode_shape=shape, chi_bounds=(50.0, 200.0))
    with pytest.raises(StcError, match="beta"):
        T.tune_location(mu=1e-2, beta=0.0, mode_shape=shape)
