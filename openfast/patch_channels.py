"""Adds the TMDI output channels to a copy of ServoDyn_IO.f90 (run by patch_openfast.sh on the patched tree).

Per nacelle, tower and substructure StC instance (1-4), and per blade StC instance and blade (1-4, 1-4: BStC1_B2_FxiT
...), in ServoDyn's style (kN, like the other load channels):
  <loc><i>_FxiT, _FyiT, _FziT   load on the structure at node T, global (Eq. 24 of the paper; 0 without node T)
  <loc><i>_FxlT, _FylT, _FzlT   the same in the local frame
  <loc><i>_XFIn, _YFIn, _ZFIn   inerter force b (xdd + xdd_P - xdd_T) per local axis
the names stc_tmdi's own channels use (README, "TMDI channel names"), 10 characters like ServoDyn's.
ServoDyn looks channel names up by binary search, so the three tables (names, indices, units) are re-sorted.
"""
import re
import sys

LOCS = ("NStC", "TStC", "SStC")
BLADES = 4   # ServoDyn's MaxBlOuts
NEW = [("FxiT", "(kN)"), ("FyiT", "(kN)"), ("FziT", "(kN)"), ("FxlT", "(kN)"), ("FylT", "(kN)"), ("FzlT", "(kN)"),
       ("XFIn", "(kN)"), ("YFIn", "(kN)"), ("ZFIn", "(kN)")]


def table(text, head):
    """(start, end, entries) of the array constructor that follows `head`."""
    i = text.index(head)
    a = text.index("(/", i) + 2
    b = text.index("/)", a)
    body = text[a:b]
    if "character(ChanLen) ::" in body:
        body = body.split("::", 1)[1]
    body = "\n".join(line.split("!", 1)[0] for line in body.splitlines())   # Fortran comments
    items = [e.strip() for e in re.split(r",", body.replace("&", " ")) if e.strip()]
    return i, b + 2, items


def main(path):
    text = open(path).read()
    if "TStC1_FxiT" in text:
        return
    m = re.search(r" *INTEGER\(IntKi\), PARAMETER\s+:: MaxOutPts\s+=\s+(\d+)", text)
    n0 = int(m.group(1))
    names, k = [], n0
    consts = []
    for loc in LOCS:
        for i in range(1, 5):
            for suffix, unit in NEW:
                k += 1
                names.append((f"{loc}{i}_{suffix}", unit))
                consts.append(f"   INTEGER(IntKi), PARAMETER      :: {loc}{i}_{suffix:<6} = {k}\n")
    for i in range(1, 5):   # blades: instance i, blade b, as ServoDyn numbers BStC<i>_B<b>_XQ
        for b in range(1, BLADES + 1):
            for suffix, unit in NEW:
                k += 1
                names.append((f"BStC{i}_B{b}_{suffix}", unit))
                consts.append(f"   INTEGER(IntKi), PARAMETER      :: BStC{i}_B{b}_{suffix:<6} = {k}\n")
    arrays = []
    for loc in LOCS:
        for suffix, _ in NEW:
            arrays.append(f"   INTEGER(IntKi), PARAMETER      :: {loc}_{suffix}(MaxStC) = (/ "
                          + ", ".join(f"{loc}{i}_{suffix}" for i in range(1, 5)) + " /)\n")
    for suffix, _ in NEW:   # (MaxStC, MaxBlOuts) like ServoDyn's BStC_XQ
        arrays.append(f"   INTEGER(IntKi), PARAMETER      :: BStC_{suffix}(MaxStC,MaxBlOuts) = reshape((/ &\n"
                      + ", &\n".join("         " + ", ".join(f"BStC{i}_B{b}_{suffix}" for i in range(1, 5))
                                     for b in range(1, BLADES + 1))
                      + " /), (/ MaxStC, MaxBlOuts /))\n")
    text = text[:m.start()] + "".join(consts) + f"   INTEGER(IntKi), PARAMETER      :: MaxOutPts    = {k}" \
        + text[m.end():]
    anchor = "   INTEGER(IntKi), PARAMETER      :: NStC_XQ(MaxStC)"
    text = text.replace(anchor, "".join(arrays) + anchor, 1)

    heads = ("CHARACTER(OutStrLenM1), PARAMETER  :: ValidParamAry(", "INTEGER(IntKi), PARAMETER :: ParamIndxAry(",
             "CHARACTER(ChanLen), PARAMETER :: ParamUnitsAry(")
    spans = [table(text, h) for h in heads]
    valid, indx, units = (s[2] for s in spans)
    # the names table's strings all have one length (an array constructor needs it): the longest name's
    wn = max(max(len(v) - 2 for v in valid), max(len(n) for n, _ in names))
    wu = len(units[0]) - 2
    rows = [(f'"{v[1:-1].strip():<{wn}}"', i, u) for v, i, u in zip(valid, indx, units)]
    rows += [(f'"{n.upper():<{wn}}"', n, f'"{u:<{wu}}"') for n, u in names]
    rows.sort(key=lambda r: r[0].strip('"').strip())
    n = len(rows)
    decl = (f"   CHARACTER(OutStrLenM1), PARAMETER  :: ValidParamAry({n}) =  (/  &\n",
            f"   INTEGER(IntKi), PARAMETER :: ParamIndxAry({n}) =  (/ &\n",
            f"   CHARACTER(ChanLen), PARAMETER :: ParamUnitsAry({n}) =  (/ character(ChanLen) :: &\n")
    for col in (2, 1, 0):   # from the end, so earlier offsets stay valid
        start, end, _ = table(text, heads[col])
        line_start = text.rindex("\n", 0, start) + 1
        body = ", &\n".join("      " + ", ".join(r[col] for r in rows[j:j + 6]) for j in range(0, n, 6))
        text = text[:line_start] + decl[col] + body + "/)" + text[end:]

    for loc in LOCS:
        anchor = f"      AllOuts({loc}_Mzl(i)) = 0.001*m%M_P(3,j)\n"
        extra = (f"      if (y%Mesh(j)%Nnodes > 1) then   ! stc_tmdi: the load at node T of a TMDI\n"
                 f"         AllOuts({loc}_FxiT(i)) = 0.001*y%Mesh(j)%Force(1,2)\n"
                 f"         AllOuts({loc}_FyiT(i)) = 0.001*y%Mesh(j)%Force(2,2)\n"
                 f"         AllOuts({loc}_FziT(i)) = 0.001*y%Mesh(j)%Force(3,2)\n"
                 f"      endif\n"
                 f"      AllOuts({loc}_FxlT(i)) = 0.001*m%F_TL(1,j)\n"
                 f"      AllOuts({loc}_FylT(i)) = 0.001*m%F_TL(2,j)\n"
                 f"      AllOuts({loc}_FzlT(i)) = 0.001*m%F_TL(3,j)\n"
                 f"      AllOuts({loc}_XFIn(i)) = 0.001*m%InerterForce(1,j)\n"
                 f"      AllOuts({loc}_YFIn(i)) = 0.001*m%InerterForce(2,j)\n"
                 f"      AllOuts({loc}_ZFIn(i)) = 0.001*m%InerterForce(3,j)\n")
        if anchor not in text:
            sys.exit(f"patch_channels.py: no {loc} output block in {path}")
        text = text.replace(anchor, anchor + extra, 1)
    anchor = "         AllOuts(BStC_Mzl(i,j)) = 0.001*m%M_P(3,j)\n"   # in the loop over blades j of instance i
    extra = ("         if (y%Mesh(j)%Nnodes > 1) then   ! stc_tmdi: the load at node T of a TMDI\n"
             "            AllOuts(BStC_FxiT(i,j)) = 0.001*y%Mesh(j)%Force(1,2)\n"
             "            AllOuts(BStC_FyiT(i,j)) = 0.001*y%Mesh(j)%Force(2,2)\n"
             "            AllOuts(BStC_FziT(i,j)) = 0.001*y%Mesh(j)%Force(3,2)\n"
             "         endif\n"
             "         AllOuts(BStC_FxlT(i,j)) = 0.001*m%F_TL(1,j)\n"
             "         AllOuts(BStC_FylT(i,j)) = 0.001*m%F_TL(2,j)\n"
             "         AllOuts(BStC_FzlT(i,j)) = 0.001*m%F_TL(3,j)\n"
             "         AllOuts(BStC_XFIn(i,j)) = 0.001*m%InerterForce(1,j)\n"
             "         AllOuts(BStC_YFIn(i,j)) = 0.001*m%InerterForce(2,j)\n"
             "         AllOuts(BStC_ZFIn(i,j)) = 0.001*m%InerterForce(3,j)\n")
    if anchor not in text:
        sys.exit(f"patch_channels.py: no BStC output block in {path}")
    text = text.replace(anchor, anchor + extra, 1)
    open(path, "w").write(text)


if __name__ == "__main__":
    main(sys.argv[1])
