"""Line edits of an StC deck that add or remove lines: the spring-force table, the prescribed-force
file lines and the TMDI layouts.

Each function takes a deck's lines and their ParsedDeck (stc_tmdi.io.deck_parse) and returns new
lines; the Deck re-parses them.  Lines that do not change keep their text.
"""
import numpy as np

from . import deck_text as tx
from .deck_layout import B_FIELDS, EXTRA_FILE_DESC, T_FIELDS, TMDI_DESC, TMDI_FIELDS, TRAILING_HEADER


def _row_text(row, like):
    toks = tx.tokens(tx.body(like), 6) if like is not None else []
    width = max((e - s for s, e, _ in toks), default=14)
    return "  ".join(f"{tx.fmt_real(v):>{width}}" for v in row)


def _replace_value(line, slot, new):
    """The line with the value of ``slot`` replaced by the text ``new``."""
    return tx.place(tx.body(line), slot.start, slot.end, slot.name_start, new) + tx.eol(line)


def table_lines(lines, p, table):
    """The lines with the spring-force table ``table`` ((n, 6) array) and NKInpSt = n."""
    lines = list(lines)
    old_rows = p.table_rows
    like = lines[old_rows[0]] if old_rows else None
    end = tx.eol(lines[p.table_units]) or "\n"
    new_rows = []
    for r, row in enumerate(table):
        if r < len(old_rows) and np.array_equal(p.table[r], row):
            new_rows.append(lines[old_rows[r]])            # unchanged row: keep its text
        else:
            new_rows.append(_row_text(row, like) + end)
    if len(table) != len(old_rows):            # the NKInpSt line follows the row count
        slot = p.slots["NKInpSt"]
        lines[slot.index] = _replace_value(lines[slot.index], slot, str(len(table)))
    drop = set(old_rows)
    anchor = old_rows[-1] if old_rows else p.table_units
    out = []
    for i, line in enumerate(lines):
        if i in drop and i != anchor:
            continue
        if i == anchor:
            if i not in drop:
                out.append(line if tx.eol(line) else line + "\n")
            out.extend(new_rows)
            continue
        out.append(line)
    return out


def files_lines(lines, p, texts):
    """The lines with the prescribed-force files ``texts`` (file names as to be written)."""
    lines = list(lines)
    old = p.files
    first = old[0][1]
    lines[first] = _replace_value(lines[first], p.slots["PrescribedForcesFile"], f'"{texts[0]}"')
    # rewrite or drop the extra lines, add new ones after the last
    extra_idx = [i for _, i in old[1:]]
    new_extra = []
    for k, t in enumerate(texts[1:], start=2):
        new_extra.append(tx.format_like(lines[first], f'"{t}"', "PrescribedForcesFile",
                                        EXTRA_FILE_DESC.format(n=k)))
    for k, i in enumerate(extra_idx):
        if k < len(texts) - 1 and tx.unquote(tx.tokens(tx.body(lines[i]), 1)[0][2])[0] == texts[k + 1]:
            new_extra[k] = lines[i]      # unchanged: keep the line as it was
    out = []
    for i, line in enumerate(lines):
        if i in extra_idx:
            continue
        out.append(line)
        if i == first:
            if new_extra and not tx.eol(out[-1]):
                out[-1] += "\n"
            out.extend(new_extra)
    return out


def layout_lines(lines, p, values, layout):
    """The lines with the TMDI fields (``values``: deck name -> number) in ``layout``
    ('mainline' drops them, 'inline', 'trailing'); the caller checks that nothing is lost."""
    if layout == p.layout:
        return list(lines)
    remove = set(p.tmdi_lines)
    if p.trailing_header is not None:
        remove.add(p.trailing_header)
    insert = {}

    def block(names, model):
        return [tx.format_like(lines[model], tx.fmt_real(values[n]), n, TMDI_DESC[n]) for n in names]

    pz = p.slots["StC_P_Z"].index
    if layout == "inline":
        insert[pz] = block(T_FIELDS, pz)
        insert[p.slots["StC_Z_C"].index] = block(B_FIELDS, p.slots["StC_Z_C"].index)
    elif layout == "trailing":
        last = p.files[-1][1]
        end = tx.eol(lines[pz]) or "\n"
        insert[last] = [TRAILING_HEADER + end] + block(TMDI_FIELDS, pz)
    out = []
    for i, line in enumerate(lines):
        if i in remove:
            continue
        if i in insert and not tx.eol(line):
            line += "\n"
        out.append(line)
        out.extend(insert.get(i, []))
    return out
