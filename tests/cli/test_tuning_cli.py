"""`stc-tmdi tune`: text, table, JSON, bad input, on-bound reporting, --plot and --write-deck."""
import json
import os
import re

import pytest

from stc_tmdi.analysis import tuning as T
from stc_tmdi.cli import main

from tests.support.helpers import DATA

BASE = ["tune", "--mu", "1e-4", "--beta", "0.1", "--phi", "0.625", "--f1", "0.179",
        "--zeta1", "0.01", "--mass", "3222e3"]
HERE = os.path.dirname(os.path.abspath(__file__))
ED = str(DATA / "rosco-iea15" / "IEA-15-240-RWT-Monopile_ElastoDyn.dat")


def _value(text, key):
    m = re.search(rf"^\s*{re.escape(key)} = (\S+)", text, re.M)
    assert m, f"{key} not printed in:\n{text}"
    return float(m.group(1))


def test_single_row_prints_the_tuning(capsys):
    assert main(BASE) == 0
    out = capsys.readouterr().out
    ref = T.tune(mu=1e-4, beta=0.1, phi=0.625, zeta1=0.01, mass=3222e3, f1=0.179)
    assert _value(out, "nu") == pytest.approx(ref.nu, rel=1e-5)
    assert _value(out, "xi_d") == pytest.approx(ref.xi_d, rel=1e-5)
    assert _value(out, "k") == pytest.approx(ref.k, rel=1e-5)
    assert _value(out, "c") == pytest.approx(ref.c, rel=1e-5)
    assert _value(out, "objective") == pytest.approx(ref.objective, rel=1e-6)
    assert 395e3 < _value(out, "k") < 403e3        # Table 2: 399.04 kN/m


def test_beta_list_gives_a_table(capsys):
    args = list(BASE)
    args[args.index("0.1")] = "0.05,0.1,0.2"
    assert main(args) == 0
    lines = [ln for ln in capsys.readouterr().out.splitlines() if ln.strip()]
    assert "k (kN/m)" in lines[0] and len(lines) == 4
    ks = [float(ln.split()[5]) for ln in lines[1:]]
    for k, (beta, k_tab) in zip(ks, [(0.05, 201.86), (0.1, 399.04), (0.2, 781.63)]):
        assert k == pytest.approx(k_tab, rel=5e-3)


def test_json_table2_in_one_call(capsys):
    args = ["tune", "--mu", "0.01,1e-4,1e-4,1e-4,1e-4,1e-4", "--beta", "0,0.05,0.1,0.2,0.3,0.4",
            "--phi", "0.625", "--f1", "0.179", "--mass", "3222e3", "--json"]
    assert main(args) == 0
    rows = json.loads(capsys.readouterr().out)
    assert len(rows) == 6
    for row, (k_tab, c_tab) in zip(rows, [(40.1, 3.59), (201.86, 15.09), (399.04, 42.33),
                                          (781.63, 117.84), (1148.44, 212.86), (1499.68, 322.58)]):
        for key in ("mu", "beta", "phi", "nu", "xi_d", "k", "c", "objective"):
            assert key in row
        assert row["k"] / 1e3 == pytest.approx(k_tab, rel=5e-3)
        assert row["c"] / 1e3 == pytest.approx(c_tab, rel=1.5e-2)
        assert row["on_bound"] == []


def test_json_single_object(capsys):
    assert main(BASE + ["--json", "--method", "pattern"]) == 0
    row = json.loads(capsys.readouterr().out)
    assert row["method"] == "pattern" and row["beta"] == 0.1 and row["phi"] == 0.625
    assert row["k"] / 1e3 == pytest.approx(399.04, rel=5e-3)
    assert row["quad_check"]["rel_change_cut"] < 1e-5


@pytest.mark.parametrize("extra,message", [
    (["--mu=-1e-4"], "mu must be >= 0"),
    (["--beta", "-0.1"], "beta must be >= 0"),
    (["--phi", "1.5"], "phi must be <= 1"),
    (["--phi=-2"], "phi must be >= -1"),
    (["--f1", "0"], "f1 must be > 0"),
    (["--f1=-0.1"], "f1 must be > 0"),
    (["--mass", "0"], "mass must be > 0"),
    (["--zeta1=-0.01"], "zeta1 must be >= 0"),
    (["--mu", "1e-4,2e-4", "--beta", "0.1,0.2,0.3"], "same length"),
    (["--beta", "x"], "comma-separated"),
    (["--mode-shape", "/nonexistent/shape.txt"], "phi or --mode-shape"),
])
def test_bad_input_exits_2_with_a_clear_message(capsys, extra, message):
    assert main(BASE + extra) == 2
    err = capsys.readouterr().err
    assert message in err and "Traceback" not in err


def test_optimum_on_the_bound_is_reported(capsys):
    assert main(BASE + ["--nu-bounds", "0,0.9"]) == 0
    cap = capsys.readouterr()
    assert "search bound" in cap.err and "nu upper" in cap.out
    assert main(BASE + ["--nu-bounds", "0,0.9", "--json"]) == 0
    assert json.loads(capsys.readouterr().out)["on_bound"] == ["nu upper"]


def test_mode_shape_and_chi(capsys):
    assert main(["tune", "--mu", "1e-4", "--beta", "0.1", "--mode-shape", ED, "--chi", "115.5",
                 "--json"]) == 0
    row = json.loads(capsys.readouterr().out)
    from stc_tmdi.analysis.modeshape import load
    shape = load(ED)
    assert row["phi"] == pytest.approx(shape(115.5)) and row["span"] == pytest.approx(shape.top - 115.5)
    assert main(["tune", "--mu", "1e-4", "--beta", "0.1", "--mode-shape", ED, "--chi-range",
                 "100,144.386", "--json"]) == 0
    cap = capsys.readouterr()
    row = json.loads(cap.out)
    assert row["chi"] == pytest.approx(100.0) and "chi lower" in row["on_bound"]
    assert "search bound" in cap.err


def test_plot_writes_a_png(tmp_path, capsys):
    png = tmp_path / "fig12.png"
    assert main(["tune", "--mu", "1e-4", "--beta", "0.05,0.1", "--phi", "0.625", "--plot", str(png)]) == 0
    data = png.read_bytes()
    assert data[:8] == b"\x89PNG\r\n\x1a\n" and len(data) > 20000
    png2 = tmp_path / "fig11.png"
    assert main(BASE + ["--method", "pattern", "--plot-search", str(png2)]) == 0
    assert png2.read_bytes()[:4] == b"\x89PNG"
    assert main(BASE + ["--plot-search", str(png2)]) == 2            # needs the pattern method
    assert "pattern" in capsys.readouterr().err


def test_write_deck(tmp_path, capsys):
    from stc_tmdi.io import deck
    out = tmp_path / "tmdi.dat"
    assert main(BASE + ["--write-deck", str(out), "--span", "28.9", "--json"]) == 0
    row = json.loads(capsys.readouterr().out)
    d = deck.read_deck(str(out))
    assert d["StC_DOF_MODE"] == 1
    assert d["StC_X_DOF"] and d["StC_Y_DOF"] and not d["StC_Z_DOF"]
    for ax in "XY":
        assert d[f"StC_{ax}_M"] == pytest.approx(row["m"])
        assert d[f"StC_{ax}_b"] == pytest.approx(row["b"])
        assert d[f"StC_{ax}_K"] == pytest.approx(row["k"], rel=1e-9)
        assert d[f"StC_{ax}_C"] == pytest.approx(row["c"], rel=1e-9)
    assert d["StC_T_Z"] == pytest.approx(-28.9)
    # Eq. 28 back from the deck gives the printed ratios
    back = T.ratios(m=d["StC_X_M"], b=d["StC_X_b"], k=d["StC_X_K"], c=d["StC_X_C"], mass=3222e3, f1=0.179)
    assert back["nu"] == pytest.approx(row["nu"], rel=1e-9) and back["xi_d"] == pytest.approx(row["xi_d"], rel=1e-9)


def test_write_deck_tmd_and_errors(tmp_path, capsys):
    from stc_tmdi.io import deck
    out = tmp_path / "tmd.dat"
    assert main(["tune", "--mu", "0.01", "--f1", "0.179", "--mass", "3222e3", "--write-deck", str(out),
                 "--axes", "x"]) == 0
    d = deck.read_deck(str(out))
    assert d.layout == "mainline" and d["StC_X_DOF"] and not d["StC_Y_DOF"]
    assert d["StC_X_K"] / 1e3 == pytest.approx(40.1, rel=5e-3)
    capsys.readouterr()
    assert main(BASE + ["--write-deck", str(out)]) == 2                      # a TMDI needs the span
    assert "span" in capsys.readouterr().err
    assert main(BASE[:-4] + ["--write-deck", str(out), "--span", "3"]) == 2  # no mass, f1
    assert "--mass" in capsys.readouterr().err
    assert main(BASE + ["--beta", "0.1,0.2", "--write-deck", str(out), "--span", "3"]) == 2
    assert "one" in capsys.readouterr().err


@pytest.mark.parametrize("opt", ["--plot", "--plot-search"])
def test_unsupported_plot_type_is_refused_before_tuning(tmp_path, capsys, opt):
    out = tmp_path / "x.xyz"
    assert main(BASE + ["--method", "pattern", opt, str(out)]) == 2
    cap = capsys.readouterr()
    assert f"{opt} {out}: unsupported image type '.xyz'" in cap.err and "Traceback" not in cap.err
    assert cap.out == "" and not out.exists()                  # nothing computed or printed


def test_write_deck_over_its_template_is_refused(tmp_path, capsys):
    import stc_tmdi.io.deck  # noqa: F401  (a missing module is a failure, not a skip)
    tpl = tmp_path / "tpl.dat"
    assert main(["tune", "--mu", "0.01", "--f1", "0.179", "--mass", "3222e3",
                 "--write-deck", str(tpl)]) == 0
    before = tpl.read_bytes()
    capsys.readouterr()
    link = tmp_path / "sub" / ".." / "tpl.dat"
    (tmp_path / "sub").mkdir()
    assert main(["tune", "--mu", "0.02", "--f1", "0.179", "--mass", "3222e3",
                 "--write-deck", str(link), "--template", str(tpl)]) == 2
    assert "is the --template deck itself" in capsys.readouterr().err
    assert tpl.read_bytes() == before
