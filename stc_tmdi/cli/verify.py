"""Verify the module against the independent network model of Eq. 25 (the paper's Section 3).

Runs the tower-top FA+SS TMDI (500 s, dt = 5e-4 s), the blade flap+edge TMDIs (100 s, three blades)
and the semi-submersible column heave TMDI (500 s, dt = 1e-4 s) with the kinematics of
stc_tmdi.cases, with the rotations set to zero and with the realistic rotations, and writes
PNG figures like the paper's Figs. 5-7, verify_errors.csv and verify_errors.md into --out.
Exits 1 when a tolerance fails: NRMSE <= 1e-6 without rotations, a discrepancy shrinking at
least 10 times when dt halves, NRMSE <= 1e-3 (tower, columns) and 1e-2 (blades) with rotations.
"""
from ..analysis.verify import CASES, verify

HELP = "compare inerter forces with the Eq. 25 reference model (paper Section 3)"


def add_arguments(p):
    p.add_argument("--case", default="all", help="tower, blade, semisub, a comma list, or all")
    p.add_argument("--out", default="verify_out", help="folder for the figures and tables")
    p.add_argument("--duration", type=float, help="run length (s, 1 to 3600) instead of each case's own")
    p.add_argument("--seed", type=int, default=0, help="seed of the kinematics, an integer >= 0 (default 0)")
    p.add_argument("-q", "--quiet", action="store_true", help="print only the checks")


def run(args):
    cases = list(CASES) if args.case == "all" else [c.strip() for c in args.case.split(",")]
    results, checks, (csv_path, md_path) = verify(cases, out_dir=args.out, duration=args.duration,
                                                  seed=args.seed, quiet=args.quiet)
    for what, value, limit, ok in checks:
        print(f"{'pass' if ok else 'FAIL'}  {what}: {value:.3e} (limit {limit:g})")
    print(f"tables: {csv_path}, {md_path}")
    return 0 if all(ok for *_, ok in checks) else 1
