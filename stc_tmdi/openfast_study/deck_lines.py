"""Edits of OpenFAST input files by their labelled lines ("value  Label  - description").

OpenFAST's input files are read line by line in a fixed order; each scalar line carries its value
first and its label second.  These functions change the value of a labelled line, or insert a
line after one, and refuse (naming the file, the line and the label) when the file does not have
the line the edit expects, so that a model of another format fails loudly rather than silently.
"""
from ..errors import DeckError


def _label(line):
    words = line.split()
    if len(words) > 2 and words[1] == "!":     # ROSCO's DISCON.IN: "value  ! Label - ..."
        return words[2]
    return words[1] if len(words) > 1 else None


def find(lines, label, path, *, after=0):
    """0-based index of the first line at or after ``after`` whose label is ``label``."""
    for i in range(after, len(lines)):
        if _label(lines[i]) == label:
            return i
    raise DeckError(path, None, label, "no line with this label", expected=f"a line 'value {label} - ...'")


def format_value(value):
    """A value as OpenFAST reads it: booleans True/False, strings quoted, numbers in full."""
    if isinstance(value, bool):
        return "True" if value else "False"
    if isinstance(value, str):
        return value if value.startswith('"') else f'"{value}"'
    if isinstance(value, float):
        return repr(value)
    return str(value)


def set_value(lines, label, value, path, *, after=0):
    """Replace the value of the line labelled ``label`` (the first at or after line ``after``),
    keeping its label and description; returns the line's index."""
    i = find(lines, label, path, after=after)
    line = lines[i]
    first = line.split()[0]
    rest = line[line.index(first) + len(first):].lstrip()
    lines[i] = f"{format_value(value):<22} {rest}"
    return i


def value(lines, label, path):
    """The raw first word of the line labelled ``label`` (quotes stripped)."""
    return lines[find(lines, label, path)].split()[0].strip('"')


def insert_after(lines, label, new_line, path):
    """Insert ``new_line`` after the line labelled ``label`` unless the file already has its label."""
    new_label = _label(new_line)
    if new_label and any(_label(line) == new_label for line in lines):
        return
    i = find(lines, label, path)
    lines.insert(i + 1, new_line)


def read(path):
    with open(path, encoding="utf-8", errors="replace") as fh:
        return fh.read().splitlines()


def write(path, lines):
    with open(path, "w", encoding="utf-8") as fh:
        fh.write("\n".join(lines) + "\n")
