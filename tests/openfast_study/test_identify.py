"""The identification of the reduced-order model's first modes and loads from OpenFAST output,
against closed forms: a damped free vibration, and a single-degree-of-freedom oscillator's exact
steady response to a harmonic load."""
import json
import math

import numpy as np
import pytest

from stc_tmdi.errors import StcError
from stc_tmdi.openfast_study import cases, identify


def _free_vibration(freq, zeta, *, dt=0.025, tmax=300.0, amplitude=0.5, offset=1.2):
    """x(t) = offset + A exp(-zeta wn t) cos(wd t): a mode released from rest at A (closed form)."""
    t = np.arange(0.0, tmax, dt)
    wn = 2 * math.pi * freq
    wd = wn * math.sqrt(1 - zeta * zeta)
    return t, offset + amplitude * np.exp(-zeta * wn * t) * (np.cos(wd * t) + zeta * wn / wd * np.sin(wd * t))


@pytest.mark.parametrize("freq,zeta", [(0.1754, 0.003), (0.1729, 0.0086), (0.1754, 0.08), (0.19, 0.02)])
def test_free_decay_recovers_frequency_and_damping(freq, zeta):
    t, x = _free_vibration(freq, zeta)
    got_f, got_z, cycles = identify.free_decay(t, x, f_guess=0.175)
    # the fitted model (offset, drift, damped cosine) is exact for this signal: what is left is the
    # least-squares solver's tolerance (1e-12) propagated, far below these bounds
    assert cycles >= identify.MIN_PERIODS
    assert got_f == pytest.approx(freq, rel=1e-6)
    assert got_z == pytest.approx(zeta, rel=1e-5)


def test_free_decay_through_noise_and_a_settling_mean():
    t, x = _free_vibration(0.1754, 0.003)
    rng = np.random.default_rng(7)
    # 1 mm of white noise (0.2 % of the release) and a mean settling by 5 cm over the record
    x = x + 1e-3 * rng.standard_normal(len(t)) + 0.05 * (1 - np.exp(-t / 100.0))
    got_f, got_z, _ = identify.free_decay(t, x, f_guess=0.175)
    # noise of 0.2 % of the amplitude over ~50 cycles: the estimate moves by well under 2 %
    assert got_f == pytest.approx(0.1754, rel=1e-4)
    assert got_z == pytest.approx(0.003, rel=0.02)


def test_free_decay_refuses_what_it_cannot_measure():
    t, x = _free_vibration(0.175, 0.5)        # gone in a period: nothing left to fit
    with pytest.raises(StcError, match="outside what this fit resolves"):
        identify.free_decay(t, x, f_guess=0.175)
    with pytest.raises(StcError, match="decayed below"):
        identify.free_decay(t, x, f_guess=0.175, t_start=100.0)
    with pytest.raises(StcError, match="non-finite"):
        identify.free_decay(t, np.where(t > 50, np.nan, x), f_guess=0.175)
    with pytest.raises(StcError, match="uniform"):
        identify.free_decay(t ** 1.01, x, f_guess=0.175)


def test_modal_force_inverts_the_oscillator():
    # steady response of M q'' + C q' + K q = F0 cos(w t): q = F0 |H| cos(w t - phase) (closed form)
    mass, freq, zeta, shape = 1.2e6, 0.175, 0.003, 0.8
    wn = 2 * math.pi * freq
    dt = 0.025
    t = np.arange(0.0, 200.0, dt)
    for f_load in (0.05, 0.175, 0.38, 1.2):
        w = 2 * math.pi * f_load
        h = 1.0 / (mass * (wn * wn - w * w + 2j * zeta * wn * w))
        f0 = 1e5
        q = np.real(f0 * h * np.exp(1j * w * t))
        got = identify.modal_force(t, shape * q, shape=shape, mass=mass, freq=freq, zeta=zeta)
        inner = slice(2, -2)                  # central differences: the ends are one-sided
        # the differences' errors: (w dt)^2 / 12 of the inertia term M w^2 q, (w dt)^2 / 6 of
        # the damping term 2 zeta M wn w q (both to leading order: 5 % margin)
        amp = mass * np.abs(f0 * h)
        bound = 1.05 * (w * dt) ** 2 * (w * w / 12 + 2 * zeta * wn * w / 6) * amp + 1e-9 * f0
        assert np.max(np.abs(got[inner] - f0 * np.cos(w * t[inner]))) <= bound, f_load


def test_force_psd_integrates_to_the_variance():
    rng = np.random.default_rng(3)
    t = np.arange(0.0, 600.0, 0.025)
    force = 2e5 * np.sin(2 * math.pi * 0.2 * t) + 1e4 * rng.standard_normal(len(t))
    f, s = identify.force_psd(t, force, f_max=20.0)
    # Parseval: the PSD's integral is the variance (Welch's Hann window is power-normalised)
    assert np.sum(s) * (f[1] - f[0]) == pytest.approx(np.var(force), rel=0.02)
    with pytest.raises(StcError, match="longer than"):
        identify.force_psd(t[:100], force[:100])


def _write_out(path, t, columns):
    from stc_tmdi.io.outfile import OutWriter
    names = ["Time"] + list(columns)
    path.parent.mkdir(parents=True, exist_ok=True)
    with OutWriter(str(path), names, ["(s)"] + ["(m)"] * len(columns), fmt="outb") as w:
        w.write(np.column_stack([t] + [columns[n] for n in names[1:]]))


def test_identify_campaign_recovers_modes_and_loads(tmp_path):
    """A stand-in campaign folder: free decays of known modes, and a no-device run whose tower top
    is an oscillator's exact response to a known harmonic load; identify recovers both."""
    from stc_tmdi.structure import identified, study
    structure = study.iea15()
    dt, tmax = 0.025, 700.0
    modes = {"fa": (0.1857, 0.0775), "ss": (0.1754, 0.0028)}
    t = np.arange(0.0, 300.0, dt)
    decay = {}
    for axis, channel in (("fa", "TwrTpTDxi"), ("ss", "TwrTpTDyi")):
        decay[channel] = _free_vibration(*modes[axis], dt=dt, tmax=300.0, offset=0.0)[1]
    work = tmp_path / "w"
    _write_out(work / "cases" / "decay" / "DLC1.2" / "IEA15.outb", t, decay)
    (work / "cases" / "decay" / "DLC1.2" / "done.json").write_text("{}")
    (work / "cases" / "decay" / "DLC1.2" / "case.json").write_text(json.dumps(cases.decay_meta("1.2")))
    # the no-device run: the steady response of each first mode to F0 cos(w t)
    tt = np.arange(0.0, tmax + dt / 2, dt)
    run, f0, f_load = {}, 2e5, 0.3
    w = 2 * math.pi * f_load
    for axis, channel, label in (("fa", "TwrTpTDxi", "FA1"), ("ss", "TwrTpTDyi", "SS1")):
        j = structure.labels.index(label)
        freq, zeta = modes[axis]
        wn = 2 * math.pi * freq
        h = 1.0 / (structure.mass[j] * (wn * wn - w * w + 2j * zeta * wn * w))
        run[channel] = structure.shapes["top"][j] * np.real(f0 * h * np.exp(1j * w * tt))
    folder = work / "cases" / "DLC1.2" / "none" / "seed0"
    _write_out(folder / "IEA15.outb", tt, run)
    (folder / "metrics.json").write_text("{}")
    (folder / "case.json").write_text(json.dumps(cases.case_meta("1.2", "none", 0)))
    # done.json (with the case.json of today's builder) marks the decay as run: identify reads it instead of running OpenFAST
    meta = identify.identify_campaign(str(work), str(tmp_path / "id.npz"), structure=structure, dlcs=("1.2",))
    assert meta["runs"] == [{"dlc": "1.2", "seed": 0}]
    data = identified.load(str(tmp_path / "id.npz"))
    for axis, (freq, zeta) in modes.items():
        assert data.modes["1.2"][axis]["freq"] == pytest.approx(freq, rel=1e-6)
        assert data.modes["1.2"][axis]["zeta"] == pytest.approx(zeta, rel=1e-5)
    s = data.structure_for(structure, "1.2")
    tl, forces, _ = data.case_loads(s, "1.2", 0, duration=tmax)
    for label in ("FA1", "SS1"):
        got = forces[2:-2, s.labels.index(label)]
        # float32 storage (6e-8) and the central differences' (w dt)^2 / 12 of the inertia term
        assert np.max(np.abs(got - f0 * np.cos(w * tl[2:-2]))) < 2e-3 * f0, label


def test_identify_keeps_an_earlier_files_runs_only_on_the_same_modes(tmp_path):
    """A campaign carried to a new work folder: the runs the new folder lacks come from the earlier
    file, but only when the free decay identified now is the earlier one's."""
    import shutil
    from stc_tmdi.errors import StcError
    from stc_tmdi.structure import identified, study
    test_identify_campaign_recovers_modes_and_loads(tmp_path)      # tmp_path/w and its id.npz
    structure = study.iea15()
    earlier = identified.load(str(tmp_path / "id.npz"))
    new = tmp_path / "new"
    shutil.copytree(tmp_path / "w", new)
    moved = new / "cases" / "DLC1.2" / "none"
    (moved / "seed0").rename(moved / "seed1")
    (moved / "seed1" / "case.json").write_text(json.dumps(cases.case_meta("1.2", "none", 1)))
    meta = identify.identify_campaign(str(new), str(tmp_path / "both.npz"), structure=structure, dlcs=("1.2",),
                                      keep=str(tmp_path / "id.npz"))
    assert [(r["dlc"], r["seed"]) for r in meta["runs"]] == [("1.2", 0), ("1.2", 1)]
    assert meta["runs"][0]["executables"] == earlier.source["openfast"]      # what the kept run ran with
    both = identified.load(str(tmp_path / "both.npz"))
    assert np.array_equal(both.loads[("1.2", 0)]["fa"], earlier.loads[("1.2", 0)]["fa"])   # kept as it was
    # a decay of another damping: the earlier loads belong to other modes and are refused
    decay = new / "cases" / "decay" / "DLC1.2" / "IEA15.outb"
    t = np.arange(0.0, 300.0, 0.025)
    _write_out(decay, t, {"TwrTpTDxi": _free_vibration(0.1857, 0.0700, dt=0.025, tmax=300.0, offset=0.0)[1],
                          "TwrTpTDyi": _free_vibration(0.1754, 0.0028, dt=0.025, tmax=300.0, offset=0.0)[1]})
    with pytest.raises(StcError, match="FA1 zeta .* not the same model and OpenFAST"):
        identify.identify_campaign(str(new), str(tmp_path / "x.npz"), structure=structure, dlcs=("1.2",),
                                   keep=str(tmp_path / "id.npz"))
    assert not (tmp_path / "x.npz").exists()
