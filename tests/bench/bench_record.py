"""What the benchmarks share: where their figures go (JSON under build/bench/, one file per
benchmark) and the quick mode of the test that checks they run (STC_BENCH_QUICK=1: small sizes,
the same code paths; its figures mean nothing)."""
import json
import os
import platform
import time

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
BENCH_DIR = os.environ.get("STC_BENCH_DIR", os.path.join(ROOT, "build", "bench"))
QUICK = os.environ.get("STC_BENCH_QUICK", "") not in ("", "0")


def record(name, figures):
    """Writes figures (a dict of numbers and strings) to BENCH_DIR/name.json; returns the path."""
    os.makedirs(BENCH_DIR, exist_ok=True)
    path = os.path.join(BENCH_DIR, f"{name}.json")
    doc = {"benchmark": name, "quick": QUICK, "when": time.strftime("%Y-%m-%dT%H:%M:%S"),
           "machine": platform.machine(), "cpus": os.cpu_count(),
           "load": os.getloadavg()[0] if hasattr(os, "getloadavg") else None, **figures}
    with open(path, "w") as fh:
        json.dump(doc, fh, indent=1)
    return path
