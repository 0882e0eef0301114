"""Case folders of the OpenFAST campaign: one self-contained folder per (DLC, device, seed).

A case folder holds every file its run reads (``openfast IEA15.fst`` in it reruns it): the model's
files that no case changes are hard links to ``work/model`` (copies where the file system has no
hard links), so that thirty cases cost little disk; the files a case changes are written new.
The changes a case makes, on top of the model (``iea15_model.EDITS``):

  IEA15.fst         TMax 700, DT 0.005, DT_Out 0.025, binary output
  InflowWind.dat    WindType 3 (TurbSim), FileName_BTS wind.bts (a hard link to work/wind/)
  SeaState.dat      WaveMod 2, WaveHs, WaveTp, WavePkShp, WaveSeed(1), WaveDir 0 (aligned)
  ElastoDyn.dat     OutList: the channels of ``results.py``; no blade-node outputs.  DLC 6.1:
                    BlPitch 90 deg, RotSpeed 0 (feathered, idling)
  AeroDyn.dat       no blade-node outputs (not needed, and they are most of the output file)
  ServoDyn.dat      NumTStC 1 and TStCfiles TStC.dat; OutList with the StC's channels with a
                    device.  DLC 6.1: PCMode 0, VSContrl 0, generator never on (idling, no
                    torque), so the controller is not called; PitNeut 90 deg, because with
                    PCMode 0 ServoDyn holds the pitch at PitNeut, not at ElastoDyn's BlPitch
                    (at 0 deg the idling rotor runs away and strikes the tower)
  TStC.dat          the device's deck of inputs/ (Table 2); without a device, the null StC
                    (``dlcs.NULL_STC_DECK`` with StC_DOF_MODE 0: no load), so that the no-device
                    run goes through OpenFAST's glue code as the device runs do (see dlcs.py)

``case_meta`` is what a case folder's case.json records; a finished case whose case.json differs
from it (an older builder) is built and run again.

A free-decay case (``build_decay_case``, for ``identify``) is the DLC's no-device case with steady
wind at the DLC's hub-height speed and shear (WindType 1), still water (WaveMod 0) and the tower
top released from DECAY_OFFSET fore-aft and side-side (TTDspFA, TTDspSS).
"""
import json
import os
import shutil

from .._paths import data_file
from ..errors import StcError
from . import deck_lines as dl
from .dlcs import DEVICE_DECKS, DLCS, DT, DT_OUT, NULL_STC_DECK, TMAX, seeds

ED_CHANNELS = ("TwrTpTDxi", "TwrTpTDyi", "YawBrTDxp", "YawBrTDyp", "YawBrTAxp", "YawBrTAyp",
               "PtfmSurge", "PtfmSway", "PtfmPitch", "PtfmRoll", "RotSpeed", "BldPitch1", "NacYaw")
SRVD_CHANNELS = ("GenPwr", "GenTq")
STC_CHANNELS = ("TStC1_XQ", "TStC1_YQ", "TStC1_XQD", "TStC1_YQD", "TStC1_XFIn", "TStC1_YFIn",
                "TStC1_Fxi", "TStC1_Fyi")
DECAY_TMAX, DECAY_OFFSET = 300.0, 0.5       # s: at 0.3 % damping 300 s is 1.5 e-folds; m
CHANGED = ("IEA15.fst", "InflowWind.dat", "SeaState.dat", "ElastoDyn.dat", "AeroDyn.dat", "ServoDyn.dat")


def case_name(dlc, device, seed):
    """Folder of a case under work/cases: DLC1.2/tmdi-0.1/seed0."""
    return os.path.join(f"DLC{dlc}", device.replace(":", "-"), f"seed{seed}")


def wind_path(work, dlc, seed):
    """The TurbSim root of the wind field of (dlc, seed): work/wind/DLC<dlc>_seed<seed>."""
    return os.path.join(work, "wind", f"DLC{dlc}_seed{seed}")


def _link(src, dst):
    try:
        os.link(src, dst)
    except OSError:
        shutil.copy2(src, dst)


def _outlist(lines, channels, path, after=0):
    """Replace the OutList that follows line ``after`` with ``channels``."""
    i = next((k for k in range(after, len(lines)) if lines[k].split()[:1] == ["OutList"]), None)
    if i is None:
        raise StcError(f"{path}: no OutList line")
    j = next((k for k in range(i + 1, len(lines)) if lines[k].lstrip().upper().startswith("END")), None)
    if j is None:
        raise StcError(f"{path}: the OutList at line {i + 1} has no END line")
    lines[i + 1:j] = [f'"{c}"' for c in channels]


def _edit(model, case, name, change):
    lines = dl.read(os.path.join(model, name))
    change(lines, os.path.join(case, name))
    dl.write(os.path.join(case, name), lines)


def case_meta(dlc, device, seed, *, tmax=TMAX):
    """The description of case (dlc, device, seed) that its case.json holds."""
    if dlc not in DLCS:
        raise StcError(f"DLC {dlc!r}: the campaign has {', '.join(DLCS)}", field="dlc")
    if device not in DEVICE_DECKS:
        raise StcError(f"device {device!r}: the campaign has {', '.join(DEVICE_DECKS)}", field="devices")
    d = DLCS[dlc]
    wind_seed, wave_seed = seeds(dlc, seed)
    meta = {"dlc": dlc, "device": device, "seed": seed, "wind_seed": wind_seed, "wave_seed": wave_seed,
            "deck": DEVICE_DECKS[device], "tmax": float(tmax), "dt": DT, "dt_out": DT_OUT,
            "wind_speed": d.wind_speed, "sigma_u": d.sigma_u, "shear": d.shear, "hs": d.hs, "tp": d.tp,
            "gamma": d.gamma, "parked": d.parked}
    if DEVICE_DECKS[device] is None:
        meta["null_stc"] = NULL_STC_DECK
    return meta


def build_case(work, dlc, device, seed, *, tmax=TMAX):
    """Write the case folder of (dlc, device, seed) under work/cases (replacing an earlier one) and
    return its path.  The wind field work/wind/DLC<dlc>_seed<seed>.bts must exist.  ``tmax`` (s):
    shorter runs for smoke tests."""
    meta = case_meta(dlc, device, seed, tmax=tmax)
    model = os.path.join(work, "model")
    bts = wind_path(work, dlc, seed) + ".bts"
    for need in (os.path.join(model, "IEA15.fst"), bts):
        if not os.path.isfile(need):
            raise StcError(f"{need} does not exist: run `stc-tmdi openfast-study setup` (the model) and the "
                           "campaign's wind step first")
    case = os.path.join(work, "cases", case_name(dlc, device, seed))
    _link_model(model, case, bts)
    deck = DEVICE_DECKS[device]
    for name, change in zip(CHANGED, _input_edits(DLCS[dlc], tmax, meta["wave_seed"], deck)):
        _edit(model, case, name, change)
    _write_stc(case, deck)
    _write_meta(case, meta)
    return case


def read_meta(case):
    """The case.json of folder ``case``, or None if it has none or it does not parse."""
    try:
        with open(os.path.join(case, "case.json")) as fh:
            return json.load(fh)
    except (OSError, ValueError):
        return None


def _write_meta(case, meta):
    with open(os.path.join(case, "case.json"), "w") as fh:
        json.dump(meta, fh, indent=1)


def _write_stc(case, deck):
    """TStC.dat: ``deck`` of inputs/, or without one the null StC (NULL_STC_DECK, StC_DOF_MODE 0)."""
    path = os.path.join(case, "TStC.dat")
    if deck:
        shutil.copy(data_file(deck), path)
        return
    lines = dl.read(data_file(NULL_STC_DECK))
    dl.set_value(lines, "StC_DOF_MODE", 0, path)
    dl.write(path, lines)


def decay_name(dlc):
    """Folder of DLC ``dlc``'s free-decay case under work/cases: decay/DLC1.2."""
    return os.path.join("decay", f"DLC{dlc}")


def build_decay_case(work, dlc, *, tmax=DECAY_TMAX, offset=DECAY_OFFSET):
    """Write DLC ``dlc``'s free-decay case folder (see the module docstring) under work/cases and
    return its path: ``tmax`` (s) long, released from ``offset`` (m) FA and SS."""
    if dlc not in DLCS:
        raise StcError(f"DLC {dlc!r}: the campaign has {', '.join(DLCS)}", field="dlc")
    d = DLCS[dlc]
    model = os.path.join(work, "model")
    if not os.path.isfile(os.path.join(model, "IEA15.fst")):
        raise StcError(f"{model}/IEA15.fst does not exist: run `stc-tmdi openfast-study setup` first")
    case = os.path.join(work, "cases", decay_name(dlc))
    _link_model(model, case, None)
    edits = list(_input_edits(d, tmax, 0, None))
    elastodyn = edits[CHANGED.index("ElastoDyn.dat")]

    def steady_wind(lines, path):
        dl.set_value(lines, "WindType", 1, path)
        dl.set_value(lines, "PropagationDir", 0.0, path)
        dl.set_value(lines, "HWindSpeed", d.wind_speed, path)
        dl.set_value(lines, "PLexp", d.shear, path)

    def still_water(lines, path):
        dl.set_value(lines, "WaveMod", 0, path)

    def released(lines, path):
        elastodyn(lines, path)
        dl.set_value(lines, "TTDspFA", float(offset), path)
        dl.set_value(lines, "TTDspSS", float(offset), path)

    for name, change in (("InflowWind.dat", steady_wind), ("SeaState.dat", still_water), ("ElastoDyn.dat", released)):
        edits[CHANGED.index(name)] = change
    for name, change in zip(CHANGED, edits):
        _edit(model, case, name, change)
    _write_stc(case, None)
    _write_meta(case, decay_meta(dlc, tmax=tmax, offset=offset))
    return case


def decay_meta(dlc, *, tmax=DECAY_TMAX, offset=DECAY_OFFSET):
    """The description of DLC ``dlc``'s free-decay case that its case.json holds."""
    d = DLCS[dlc]
    return {"dlc": dlc, "decay": True, "tmax": float(tmax), "offset": float(offset), "dt": DT,
            "dt_out": DT_OUT, "wind_speed": d.wind_speed, "shear": d.shear, "parked": d.parked,
            "null_stc": NULL_STC_DECK}


def _link_model(model, case, bts):
    """A fresh folder ``case`` with the model's files hard-linked in (but the CHANGED inputs, which
    the case writes) and the wind field ``bts`` (None: steady wind) as wind.bts."""
    shutil.rmtree(case, ignore_errors=True)
    os.makedirs(case)
    for root, _, files in os.walk(model):
        rel = os.path.relpath(root, model)
        os.makedirs(os.path.join(case, rel), exist_ok=True)
        for f in files:
            if rel == "." and f in CHANGED:
                continue
            _link(os.path.join(root, f), os.path.join(case, rel, f))
    if bts is not None:
        _link(bts, os.path.join(case, "wind.bts"))


def _input_edits(d, tmax, wave_seed, deck):
    """The edits of the CHANGED inputs for DLC ``d``, in CHANGED's order: each change(lines, path)
    sets the case's values in the model's lines."""
    def fst(lines, path):
        dl.set_value(lines, "TMax", float(tmax), path)
        dl.set_value(lines, "DT", DT, path)
        dl.set_value(lines, "DT_Out", DT_OUT, path)
        dl.set_value(lines, "OutFileFmt", 2, path)
        dl.set_value(lines, "SttsTime", 60.0, path)

    def inflow(lines, path):
        dl.set_value(lines, "WindType", 3, path)
        dl.set_value(lines, "PropagationDir", 0.0, path)
        dl.set_value(lines, "FileName_BTS", "wind.bts", path)

    def sea(lines, path):
        dl.set_value(lines, "WaveMod", 2, path)
        dl.set_value(lines, "WaveHs", d.hs, path)
        dl.set_value(lines, "WaveTp", d.tp, path)
        dl.set_value(lines, "WavePkShp", d.gamma, path)
        dl.set_value(lines, "WaveDir", 0.0, path)
        dl.set_value(lines, "WaveSeed(1)", wave_seed, path)

    def elastodyn(lines, path):
        if d.parked:
            for k in (1, 2, 3):
                dl.set_value(lines, f"BlPitch({k})", 90.0, path)
            dl.set_value(lines, "RotSpeed", 0.0, path)
        _outlist(lines, ED_CHANNELS, path)
        dl.set_value(lines, "BldNd_BladesOut", 0, path)

    def aerodyn(lines, path):
        dl.set_value(lines, "BldNd_BladesOut", 0, path)

    def servodyn(lines, path):
        if d.parked:
            dl.set_value(lines, "PCMode", 0, path)
            for k in (1, 2, 3):
                dl.set_value(lines, f"PitNeut({k})", 90.0, path)
            dl.set_value(lines, "VSContrl", 0, path)
            dl.set_value(lines, "GenTiStr", True, path)
            dl.set_value(lines, "TimGenOn", 9999.9, path)
        dl.set_value(lines, "NumTStC", 1, path)
        dl.set_value(lines, "TStCfiles", "TStC.dat", path)
        _outlist(lines, SRVD_CHANNELS + (STC_CHANNELS if deck else ()), path)

    return fst, inflow, sea, elastodyn, aerodyn, servodyn
