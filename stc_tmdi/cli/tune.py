"""Optimal TMD(I) tuning for a structure's first mode (paper Section 4.2, Eqs. 27-29).

Give the mode (--f1, --zeta1, --mass) and the device (--mu, --beta, and --phi or a mode shape
with the inerter height --chi); get the optimal frequency and damping ratios nu, xi_d, the
stiffness k and damping c, and the objective A = int_0^inf |H(g)|^2 dg (exact; the paper's
quadrature up to a cut-off with --method pattern), over the normalised frequency g = w / w1.

--mu and --beta take comma-separated lists: one value is used for every row, two lists of
the same length are paired (Table 2 of the paper:
--mu 0.01,1e-4,1e-4,1e-4,1e-4,1e-4 --beta 0,0.05,0.1,0.2,0.3,0.4).  With a mode shape and no
--chi, the inerter height chi is optimised too (within --chi-range).

--json prints one object (one row) or a list of objects; keys mu, beta, phi, nu, xi_d,
k (N/m), c (N s/m), objective, and more.  --write-deck writes a TMDI deck (StC_DOF_MODE 1,
the chosen axes, T at --span below P), --plot draws the FRFs like the paper's Fig. 12.
"""
import json
import os
import sys
import warnings

import numpy as np

from ..errors import StcError, StcWarning
from .figure import check_figure

HELP = "optimal TMD/TMDI stiffness and damping for a structure's first mode (paper Sec. 4.2)"


def add_arguments(p):
    g = p.add_argument_group("device and structure")
    g.add_argument("--mu", required=True, help="mass ratio m/M (comma-separated list allowed)")
    g.add_argument("--beta", default="0", help="inertance ratio b/M (list allowed; default 0: TMD)")
    g.add_argument("--phi", type=float, default=None,
                   help="mode shape phi1(chi) at the inerter terminal T, in [-1, 1]")
    g.add_argument("--f1", type=float, default=None, help="first natural frequency (Hz)")
    # default xi_1 = 1 %: paper Sec. 4.2
    g.add_argument("--zeta1", type=float, default=0.01, help="damping ratio of the mode (default 0.01)")
    g.add_argument("--mass", type=float, default=None, help="generalized mass M of the structure (kg)")
    s = p.add_argument_group("mode shape (instead of --phi)")
    s.add_argument("--mode-shape", nargs="+", metavar="FILE",
                   help="ElastoDyn main file and/or tower file (with a SubDyn file for a monopile; "
                        "the main file also gives the generalised mass), or a table of height and shape")
    s.add_argument("--mode", default="FA1", help="ElastoDyn mode: FA1 (default), SS1, FA2, SS2")
    s.add_argument("--chi", type=float, default=None,
                   help="height of T in the mode shape's heights (m); omitted: optimised")
    s.add_argument("--chi-range", default=None, metavar="LO,HI",
                   help="heights allowed for T when chi is optimised (default the whole shape)")
    o = p.add_argument_group("optimiser")
    o.add_argument("--method", choices=("exact", "pattern"), default="exact",
                   help="exact: Lyapunov H2 + L-BFGS-B (default); pattern: the paper's quadrature "
                        "and pattern search")
    o.add_argument("--rtol", type=float, default=None,
                   help="pattern: relative change of the objective to stop (default 1e-2)")
    # the paper's search bounds (Sec. 4.2), as tuning.BOUNDS
    o.add_argument("--nu-bounds", default="0,2", metavar="LO,HI", help="search bounds of nu (0,2)")
    o.add_argument("--xi-bounds", default="0,2", metavar="LO,HI", help="search bounds of xi_d (0,2)")
    o.add_argument("--g-cut", type=float, default=None, help="pattern: cut-off w_c/w1 (default 20)")
    r = p.add_argument_group("output")
    r.add_argument("--json", action="store_true", help="print JSON instead of text")
    r.add_argument("--plot", metavar="PNG", help="draw the FRFs of the tuned devices (Fig. 12)")
    r.add_argument("--plot-search", metavar="PNG",
                   help="with --method pattern: draw the search iterations (like Fig. 11)")
    r.add_argument("--tmd-mu", type=float, default=0.01,        # the TMD of Table 2 and Fig. 12 (mu = 1 %)
                   help="reference TMD mass ratio drawn by --plot when no row has beta = 0 "
                        "(default 0.01, 0: none)")
    r.add_argument("--g-range", default="0.6,1.4", metavar="LO,HI",     # chosen: the tuned peaks of Fig. 12
                   help="normalised frequency range of --plot (default 0.6,1.4)")
    d = p.add_argument_group("deck")
    d.add_argument("--write-deck", metavar="OUT", help="write a TMDI deck with the tuned values")
    d.add_argument("--template", metavar="DECK", help="deck to start from (other fields kept)")
    d.add_argument("--span", type=float, default=None,
                   help="inerter span h (m): T at StC_T_Z = -h below P (default top - chi)")
    d.add_argument("--axes", default="x,y", help="axes of the deck to fill: x, y, z (default x,y)")


def _floats(text, name):
    try:
        vals = [float(v) for v in str(text).split(",") if v.strip()]
    except ValueError:
        raise StcError(f"--{name}: not a comma-separated list of numbers: {text!r}", field=name) from None
    if not vals:
        raise StcError(f"--{name}: no value given", field=name)
    return vals


def _pair(text, name):
    vals = _floats(text, name)
    if len(vals) != 2:
        raise StcError(f"--{name}: expected LO,HI, got {text!r}", field=name)
    return tuple(vals)


def _rows(args):
    mus, betas = _floats(args.mu, "mu"), _floats(args.beta, "beta")
    if len(mus) > 1 and len(betas) > 1 and len(mus) != len(betas):
        raise StcError(f"--mu has {len(mus)} values and --beta {len(betas)}: give one value or "
                       f"lists of the same length", field="mu")
    n = max(len(mus), len(betas))
    return [(mus[i] if len(mus) > 1 else mus[0], betas[i] if len(betas) > 1 else betas[0])
            for i in range(n)]


def _tune_all(args):
    from ..analysis import tuning
    if args.f1 is not None and not args.f1 > 0:
        raise StcError(f"--f1 must be > 0 Hz, got {args.f1:g}", field="f1")
    if args.mass is not None and not args.mass > 0:
        raise StcError(f"--mass must be > 0 kg, got {args.mass:g}", field="mass")
    shape = None
    if args.mode_shape:
        if args.phi is not None:
            raise StcError("give --phi or --mode-shape, not both", field="phi")
        from ..analysis import modeshape
        from ..structure.openfast_model import check_mass, mode_shape_mass
        modal, files = mode_shape_mass(args.mode_shape, args.mode)
        args.mass = check_mass(args.mass, modal, args.mode.upper())
        shape = modeshape.load(files, mode=args.mode)
    elif args.chi is not None or args.chi_range is not None:
        raise StcError("--chi and --chi-range need --mode-shape", field="chi")
    kw = dict(zeta1=args.zeta1, method=args.method, mass=args.mass, f1=args.f1,
              bounds=(_pair(args.nu_bounds, "nu-bounds"), _pair(args.xi_bounds, "xi-bounds")))
    if args.rtol is not None:
        kw["rtol"] = args.rtol
    if args.g_cut is not None:
        kw["g_cut"] = args.g_cut
    results = []
    for mu, beta in _rows(args):
        if shape is None:
            phi = 1.0 if args.phi is None else args.phi
            if beta > 0 and args.phi is None:
                raise StcError(f"beta = {beta:g} needs --phi (phi1 at the inerter terminal) or "
                               f"--mode-shape", field="phi")
            res = tuning.tune(mu=mu, beta=beta, phi=phi, **kw)
        elif beta == 0:
            res = tuning.tune(mu=mu, beta=0.0, phi=1.0, **kw)      # a TMD: no inerter, no chi
        elif args.chi is not None:
            res = tuning.tune(mu=mu, beta=beta, phi=shape(args.chi), **kw)
            res.chi, res.span = args.chi, shape.top - args.chi
        else:
            rng = None if args.chi_range is None else _pair(args.chi_range, "chi-range")
            res = tuning.tune_location(mu=mu, beta=beta, mode_shape=shape, chi_bounds=rng, **kw)
        results.append(res)
    return results, shape


def _fmt(v, scale=1.0, spec=".6g"):
    return "-" if v is None else format(v / scale, spec)


def _print_text(results, out):
    def note(r):
        return f"  [optimum on the search bound: {', '.join(r.on_bound)}]" if r.on_bound else ""
    if len(results) == 1:
        r = results[0]
        lines = [("mu", _fmt(r.mu)), ("beta", _fmt(r.beta)), ("phi", _fmt(r.phi))]
        if r.chi is not None:
            lines += [("chi", _fmt(r.chi)), ("span", _fmt(r.span))]
        lines += [("nu", _fmt(r.nu, spec=".6f")), ("xi_d", _fmt(r.xi_d, spec=".6f")),
                  ("k", f"{_fmt(r.k, spec='.6g')} N/m" if r.k is not None else "- (needs --mass and --f1)"),
                  ("c", f"{_fmt(r.c, spec='.6g')} N s/m" if r.c is not None else "- (needs --mass and --f1)"),
                  ("objective", f"{r.objective:.8g}  (int_0^{'inf' if r.method == 'exact' else 'g_c'}"
                                f" |H(g)|^2 dg, {r.method})"),
                  ("peak |H|", _fmt(r.peaks.get("displacement"), spec=".4g")),
                  ("peak inerter force / F0", _fmt(r.peaks.get("inerter_force"), spec=".4g")),
                  ("peak stroke / u_st", _fmt(r.peaks.get("stroke"), spec=".4g"))]
        for key, val in lines:
            print(f"{key:>24} = {val}", file=out)
        if r.on_bound:
            print(f"note: {note(r).strip(' []')}", file=out)
        return
    has_chi = any(r.chi is not None for r in results)
    head = ["mu", "beta", "phi"] + (["chi"] if has_chi else []) + \
           ["nu", "xi_d", "k (kN/m)", "c (kNs/m)", "objective", "|H|max", "|Fb|max/F0"]
    rows = []
    for r in results:
        row = [_fmt(r.mu, spec=".4g"), _fmt(r.beta, spec=".4g"), _fmt(r.phi, spec=".4g")]
        if has_chi:
            row.append(_fmt(r.chi, spec=".4g"))
        row += [f"{r.nu:.6f}", f"{r.xi_d:.6f}", _fmt(r.k, 1e3, ".2f"), _fmt(r.c, 1e3, ".2f"),
                f"{r.objective:.6g}", _fmt(r.peaks.get("displacement"), spec=".4g"),
                _fmt(r.peaks.get("inerter_force"), spec=".4g")]
        rows.append(row)
    widths = [max(len(h), *(len(row[i]) for row in rows)) for i, h in enumerate(head)]
    print("  ".join(h.rjust(w) for h, w in zip(head, widths)), file=out)
    for row, r in zip(rows, results):
        print("  ".join(c.rjust(w) for c, w in zip(row, widths)) + note(r), file=out)


def _write_deck(args, results):
    from ..analysis import tuning_deck
    from ..io.deck import write_deck
    if len(results) != 1:
        raise StcError(f"--write-deck writes one device: give one (mu, beta) row, got {len(results)}",
                       field="write_deck")
    values = tuning_deck.deck_values(results[0], axes=args.axes, span=args.span)
    write_deck(tuning_deck.deck_from_tuning(results[0], axes=args.axes, span=args.span,
                                            template=args.template), args.write_deck)
    return values


def _plot(args, results):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from ..analysis import tuning
    lo, hi = _pair(args.g_range, "g-range")
    if not 0 <= lo < hi:
        raise StcError(f"--g-range must have 0 <= LO < HI, got {args.g_range!r}", field="g-range")
    g = np.linspace(lo, hi, 4001)          # chosen: resolves peaks of half-width zeta1 = 1 % over the range
    curves = []
    if args.tmd_mu and not any(r.beta == 0 for r in results):
        ref = tuning.tune(mu=args.tmd_mu, beta=0.0, zeta1=args.zeta1, method="exact")
        curves.append((ref, f"TMD $\\mu$={ref.mu:.3g} (reference)"))
    for r in results:
        label = (f"TMD $\\mu$={r.mu:.3g}" if r.beta == 0 else
                 f"TMDI $\\mu$={r.mu:.3g}, $\\beta$={r.beta:.3g}")
        curves.append((r, label))
    fig, (ax1, ax2) = plt.subplots(1, 2, figsize=(12, 4.8))
    zeta1 = results[0].zeta1
    h0 = 1.0 / (1.0 - g ** 2 + 2j * zeta1 * g)                 # the bare structure (Eq. 27, no device)
    ax1.plot(g, np.abs(h0), color="0.6", lw=1, ls=":", label="no device")
    colors = plt.rcParams["axes.prop_cycle"].by_key()["color"]
    for i, (r, label) in enumerate(curves):                  # same colour for a device in both panels
        resp, color = r.responses(g), colors[i % len(colors)]
        ax1.plot(g, np.abs(resp["displacement"]), lw=1.4, ls="--" if r.beta == 0 else "-",
                 color=color, label=label)
        if r.beta > 0:
            ax2.plot(g, np.abs(resp["inerter_force"]), lw=1.4, color=color, label=label)
    for ax in (ax1, ax2):
        ax.axvspan(0.9, 1.1, color="0.92", zorder=0)            # chosen: shade +-10 % about resonance
        ax.set_xlim(lo, hi)
        ax.set_xlabel(r"normalised frequency $g = \omega/\omega_1$")
        ax.grid(True, alpha=0.3)
    top = max(np.abs(r.responses(g)["displacement"]).max() for r, _ in curves)
    ax1.set_ylim(0, 1.6 * top)                               # chosen: room for the legend
    ax1.set_ylabel(r"$|H(\omega)|$ (tower-top displacement / static)")
    ax1.set_title(f"Optimally tuned TMD(I)s, Eq. 27 ($\\xi_1$ = {zeta1:g})")
    ax1.legend(fontsize=8)
    ax2.set_ylabel(r"|inerter force| / $F_0$")
    ax2.set_title("Inerter force FRF at the optimum")
    if ax2.lines:
        ax2.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(args.plot, dpi=120)                          # chosen: screen resolution
    plt.close(fig)


def _plot_search(args, results):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    r = results[0]
    if r.search is None:
        raise StcError("--plot-search needs --method pattern", field="plot_search")
    hist = r.search.history
    fig, axes = plt.subplots(1, len(hist), figsize=(4.2 * len(hist), 3.8), squeeze=False)
    for ax, h, k in zip(axes[0], hist, range(1, len(hist) + 1)):
        gx, gy = h["grids"]
        v = np.where(np.isfinite(h["values"]), h["values"], np.nan)
        cs = ax.contourf(gx, gy, np.log10(v).T, levels=30, cmap="viridis")   # chosen: like Fig. 11
        (x, y), best = h["best"]
        ax.plot(x, y, "o", color="red")
        ax.set_title(f"iteration {k}: A = {best:.5g}\n$\\nu$ = {x:.4f}, $\\xi_d$ = {y:.4f}", fontsize=9)
        ax.set_xlabel(r"$\nu$")
        ax.set_ylabel(r"$\xi_d$")
        fig.colorbar(cs, ax=ax, label=r"$\log_{10} A$")
    fig.tight_layout()
    fig.savefig(args.plot_search, dpi=110)                   # chosen: screen resolution
    plt.close(fig)


def _check_outputs(args):
    """Refuse bad output paths before tuning (which may take a while)."""
    if args.plot:
        check_figure(args.plot, option="--plot")
    if args.plot_search:
        check_figure(args.plot_search, option="--plot-search")
    if args.write_deck and args.template and os.path.exists(args.template) and \
            os.path.realpath(args.write_deck) == os.path.realpath(args.template):
        raise StcError(f"--write-deck {args.write_deck} is the --template deck itself; write the "
                       f"tuned deck to another file", field="write_deck")


def run(args):
    _check_outputs(args)
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always", StcWarning)
        try:
            results, _ = _tune_all(args)
            deck_values = _write_deck(args, results) if args.write_deck else None
        finally:
            for w in caught:                                  # stderr: JSON on stdout stays clean
                if issubclass(w.category, StcWarning):
                    print(f"stc-tmdi tune: warning: {w.message}", file=sys.stderr)
                else:
                    warnings.showwarning(w.message, w.category, w.filename, w.lineno)
    if args.plot:
        _plot(args, results)
    if args.plot_search:
        _plot_search(args, results)
    if args.json:
        dicts = [r.as_dict() for r in results]
        if deck_values is not None:
            dicts[0]["deck"] = dict(path=args.write_deck, **deck_values)
        print(json.dumps(dicts[0] if len(dicts) == 1 else dicts, indent=2))
    else:
        _print_text(results, sys.stdout)
        if args.write_deck:
            print(f"wrote {args.write_deck}", file=sys.stdout)
        if args.plot:
            print(f"wrote {args.plot}", file=sys.stdout)
        if args.plot_search:
            print(f"wrote {args.plot_search}", file=sys.stdout)
    return 0
