"""Test session set-up: a one-line hint when the compiled core is missing, and no silent skips.

A skip must name what is missing (a system tool such as gfortran or octave-cli, a test dependency),
and every skip reason is listed in the summary.  Under ``--no-skip``, ``STC_TMDI_NO_SKIP=1`` or
``CI=true`` (``.ci/run`` sets the first; CI installs every tool) a skip is reported as a failure.
"""
import os
import sys
from pathlib import Path

import pytest

BUILD_HINT = ("build it first: `make setup` (pip install -e '.[test]'), or in place "
              "`python3 setup.py build_ext --inplace`")


def pytest_addoption(parser):
    parser.addoption("--no-skip", action="store_true",
                     help="report every skipped test as a failure (also STC_TMDI_NO_SKIP=1 or CI=true)")


def _no_skip(config):
    env = os.environ.get("STC_TMDI_NO_SKIP", "").strip().lower() not in ("", "0", "false", "no")
    return config.getoption("--no-skip") or env or os.environ.get("CI", "").lower() == "true"


def pytest_configure(config):
    # Without the compiled extension every test module fails to import: one clear line instead.
    try:
        import stc_tmdi
        stc_tmdi.Model                                # noqa: B018 (the core behind the public API)
    except ImportError as err:
        pytest.exit(f"stc_tmdi (with its compiled C core) cannot be imported ({err}); {BUILD_HINT}",
                    returncode=pytest.ExitCode.USAGE_ERROR)
    # An editable install elsewhere maps the extension to its own build: an unbuilt checkout would
    # then test its Python against another checkout's C core without a word.
    package = Path(stc_tmdi.__file__).resolve().parent
    for name, module in list(sys.modules.items()):
        path = getattr(module, "__file__", None) or ""
        if name.startswith("stc_tmdi") and path.endswith((".so", ".pyd")) \
                and package not in Path(path).resolve().parents:
            pytest.exit(f"the compiled core imported ({path}) is not this checkout's ({package}); {BUILD_HINT}",
                        returncode=pytest.ExitCode.USAGE_ERROR)
    if "s" not in config.option.reportchars and "a" not in config.option.reportchars:
        config.option.reportchars += "s"              # every skip shows its reason in the summary
    config._stc_no_skip = _no_skip(config)


def _as_failure(report, config):
    if not getattr(config, "_stc_no_skip", False) or not report.skipped or hasattr(report, "wasxfail"):
        return
    reason = report.longrepr[2] if isinstance(report.longrepr, tuple) else str(report.longrepr)
    report.outcome = "failed"
    report.longrepr = f"skipped where skips are failures (--no-skip, STC_TMDI_NO_SKIP or CI): {reason}"


@pytest.hookimpl(hookwrapper=True)
def pytest_runtest_makereport(item, call):
    outcome = yield
    _as_failure(outcome.get_result(), item.config)


@pytest.hookimpl(hookwrapper=True)
def pytest_make_collect_report(collector):
    outcome = yield
    _as_failure(outcome.get_result(), collector.config)


def pytest_collection_modifyitems(config, items):
    # The OpenFAST tests need builds of OpenFAST (`make test-openfast` sets STC_OPENFAST_WORK): without
    # them they are deselected, not skipped, so the plain suite neither skips nor builds OpenFAST.
    if os.environ.get("STC_OPENFAST_WORK"):
        return
    keep = [item for item in items if item.get_closest_marker("openfast") is None]
    if len(keep) != len(items):
        config.hook.pytest_deselected(items=[item for item in items if item not in keep])
        items[:] = keep


@pytest.fixture(scope="session")
def rosco_wheel():
    """The rosco 2.10.6 wheel: $STC_ROSCO_WHEEL, else downloaded once into ~/.cache/stc_tmdi."""
    path = os.environ.get("STC_ROSCO_WHEEL")
    if path:
        return path
    cache = os.path.join(os.path.expanduser("~"), ".cache", "stc_tmdi", "rosco")
    try:
        return _iea15_model()._wheel(cache.rsplit(os.sep, 1)[0])
    except Exception as exc:      # no registry: a skip, which CI (STC_TMDI_NO_SKIP) turns into a failure
        pytest.skip(f"the rosco {_iea15_model().ROSCO_VERSION} wheel could not be had: {exc}")


def _iea15_model():
    from stc_tmdi.openfast_study import iea15_model
    return iea15_model
