"""`stc-tmdi plot`: time histories and PSDs to PNG, channel selection and its errors."""
import numpy as np
import pytest

from stc_tmdi.driver.channels import channel_table
from stc_tmdi.cli import main
from stc_tmdi.cli.plot import psd, select_channels
from stc_tmdi.errors import StcError
from stc_tmdi.io.outfile import OutWriter

F0 = 0.18


@pytest.fixture()
def outfile(tmp_path):
    tab = channel_table("tower", 1, 1, True)
    names, units = [n for n, _ in tab], [u for _, u in tab]
    dt = 0.05
    t = dt * np.arange(6000)
    data = np.zeros((len(t), len(names)))
    data[:, 0] = t
    data[:, 1] = 0.3 * np.sin(2 * np.pi * F0 * t)             # TStC1_XQ
    data[:, names.index("TStC1_XFIn")] = 40 * np.cos(2 * np.pi * 0.5 * t)
    data[:, names.index("TStC1_Fxi")] = np.exp(-t / 50)
    p = tmp_path / "run.outb"
    with OutWriter(p, names, units, description="plot test") as w:
        w.write(data)
    return p


def _png_ok(path, min_colored=0.01):
    import matplotlib.image as mpimg
    assert path.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    img = mpimg.imread(str(path))
    colored = np.mean(np.abs(img[..., :3] - 1.0).sum(axis=-1) > 0.1)   # not-white pixels
    assert colored > min_colored
    return img


def test_time_histories_png(outfile, tmp_path, capsys):
    png = tmp_path / "h.png"
    assert main(["plot", str(outfile), "TStC1_XQ", "tstc1_xfin", "-o", str(png)]) == 0
    img = _png_ok(png)
    assert img.shape[0] > img.shape[1] * 0.5          # two stacked panels
    assert "wrote" in capsys.readouterr().out


def test_psd_png_and_default_name(outfile):
    assert main(["plot", str(outfile), "TStC1_X*", "--psd", "--tmin", "20", "--dpi", "60"]) == 0
    _png_ok(outfile.with_name("run_psd.png"))
    assert main(["plot", str(outfile), "TStC1_Fxi", "--dpi", "60"]) == 0
    _png_ok(outfile.with_name("run.png"))


def test_psd_peak_and_parseval():
    dt = 0.05
    t = dt * np.arange(8000)
    x = 0.3 * np.sin(2 * np.pi * F0 * t) + 2.0
    f, p = psd(t, x)
    assert abs(f[np.argmax(p)] - F0) <= (f[1] - f[0])
    assert np.trapezoid(p, f) == pytest.approx(0.3 ** 2 / 2, rel=0.05)   # variance, mean removed
    with pytest.raises(StcError):
        psd(t, x, nperseg=4)


def test_unknown_channel_lists_close_matches(outfile, capsys):
    assert main(["plot", str(outfile), "TStC1_XFIx"]) == 2
    err = capsys.readouterr().err
    assert "no channel 'TStC1_XFIx'" in err and "TStC1_XFIn" in err
    assert main(["plot", str(outfile), "Nothing_like_it"]) == 2
    assert "channels: TStC1_XQ" in capsys.readouterr().err


def test_select_channels_and_windows(outfile, capsys):
    names = ["Time", "TStC1_XQ", "TStC1_XQD", "TStC1_YQ"]
    assert select_channels(names, ["tstc1_x*", "TStC1_XQ"]) == [1, 2]
    assert select_channels(names, ["*"]) == [1, 2, 3]
    with pytest.raises(StcError):
        select_channels(names, ["TStC1_ZQ"])
    assert main(["plot", str(outfile), "TStC1_XQ", "--tmin", "1000"]) == 2
    assert "samples in the time window" in capsys.readouterr().err
    assert main(["plot", str(outfile), "TStC1_XQ", "--psd", "--nperseg", "3"]) == 2


@pytest.mark.parametrize("n,nper", [(5000, None), (4097, 333), (999, 9)])
def test_psd_equals_scipy_welch(n, nper):
    welch = pytest.importorskip("scipy.signal").welch
    rng = np.random.default_rng(n)
    t = 0.05 * np.arange(n)
    x = rng.normal(size=n) + np.sin(t) + 3.0
    f, p = psd(t, x, nper)
    f2, p2 = welch(x, fs=20.0, nperseg=nper or max(64, n // 4))
    np.testing.assert_allclose(f, f2, atol=1e-12)
    np.testing.assert_allclose(p, p2, rtol=1e-10, atol=1e-12 * p2.max())


@pytest.mark.parametrize("extra,message", [
    (["-o", "p.xyz"], "unsupported image type '.xyz'"),
    (["--dpi", "0"], "--dpi must be 10..1200"),
    (["--dpi", "-5"], "--dpi must be 10..1200"),
    (["--dpi", "100000"], "--dpi must be 10..1200"),
])
def test_bad_image_type_or_dpi_is_a_one_line_error(outfile, tmp_path, capsys, extra, message):
    extra = [str(tmp_path / a) if a.endswith(".xyz") else a for a in extra]
    assert main(["plot", str(outfile), "TStC1_XQ"] + extra) == 2
    err = capsys.readouterr().err
    assert message in err and "Traceback" not in err
    assert not list(tmp_path.glob("*.xyz")) and not outfile.with_name("run.png").exists()


def test_check_figure_accepts_the_agg_types(tmp_path):
    from stc_tmdi.cli.figure import check_figure
    for name in ("a.png", "a.PDF", "a.svg", "noext"):
        check_figure(tmp_path / name, dpi=120)
    with pytest.raises(StcError, match="--plot"):
        check_figure("a.docx", option="--plot")


@pytest.mark.parametrize("nper", ["0", "-3", "7"])
def test_nperseg_below_8_is_refused(outfile, capsys, nper):
    assert main(["plot", str(outfile), "TStC1_XQ", "--psd", "--nperseg", nper]) == 2
    assert "--nperseg must be at least 8" in capsys.readouterr().err
    with pytest.raises(StcError, match="8.."):
        psd(np.arange(100.0), np.zeros(100), nperseg=int(nper))
