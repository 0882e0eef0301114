#!/usr/bin/env python3
"""The layout rules of the C core (docs/c-layout.md), checked on a source folder (default csrc/src).

A module is a stem: stc_tmd.c and stc_tmd.h are module stc_tmd; a header without a .c is a module
of its own.  Module A depends on module B when a file of A includes B's header (`#include "B.h"`)
or when A's object calls or reads a symbol that B's object defines (the undefined symbols of A's
object, `nm`, each compiled alone with `cc -c -O0`, so every call is a symbol).  The rules:

1. no cycle among the modules (include and call edges together);
2. a header declares functions of its own .c only (a header without a .c declares none: it holds
   types, macros and static inline functions);
3. a name's prefix tells its file: an external symbol of module stc_x is stc_x or stc_x_...; the
   longest stem that prefixes a name is the module that must define it (stc_tmd_avx2_output is
   stc_tmd_avx2.c's, not stc_tmd.c's).  The public API (StC_..., declared in csrc/include) is exempt.

Needs only a C compiler and binutils' nm.  Exit status 0 when every rule holds, 1 otherwise (each
broken rule on a line of its own), 2 when the tools fail.

    python3 tools/check_c_layout.py [SRC_DIR] [--include DIR]... [--cc CC] [--verbose]
"""
import argparse
import os
import re
import subprocess
import sys
import tempfile

INCLUDE_RE = re.compile(r'^\s*#\s*include\s+"([^"]+)"', re.M)
IDENT_RE = re.compile(r"\b([A-Za-z_]\w*)\s*\(")
NOT_NAMES = {"__attribute__", "_Static_assert", "_Alignas", "sizeof", "offsetof", "defined", "if",
             "while", "for", "switch", "return"}


def strip_comments(text):
    text = re.sub(r"/\*.*?\*/", " ", text, flags=re.S)
    return re.sub(r"//[^\n]*", " ", text)


def top_level(text):
    """The text at brace depth 0, each braced block replaced by ';' (a function body or a struct
    ends a statement), the preprocessor lines removed (with their continuations)."""
    text = re.sub(r"^\s*#(?:[^\n]*\\\n)*[^\n]*", " ", strip_comments(text), flags=re.M)
    out, depth = [], 0
    for ch in text:
        if ch == "{":
            if depth == 0:
                out.append(";")
            depth += 1
        elif ch == "}":
            depth = max(depth - 1, 0)
        elif depth == 0:
            out.append(ch)
    return "".join(out)


def static_macros(texts):
    """Macros that expand to a storage class `static` (STC_BULK: static inline ...)."""
    names = set()
    for text in texts:
        for m in re.finditer(r"^\s*#\s*define\s+(\w+)\s+((?:[^\n]*\\\n)*[^\n]*)", strip_comments(text), re.M):
            if re.search(r"\bstatic\b", m.group(2)):
                names.add(m.group(1))
    return names


def declared_functions(header_text, statics=frozenset()):
    """Names of the non-static functions a header declares (prototypes at file scope)."""
    names = set()
    for stmt in top_level(header_text).split(";"):
        s = " ".join(stmt.split())
        if not s or re.match(r"(typedef|enum|struct|union)\b", s):
            continue
        if ({"static"} | set(statics)) & set(re.findall(r"\w+", s.split("(")[0])):
            continue
        for m in IDENT_RE.finditer(s):
            name = m.group(1)
            if name in NOT_NAMES or name.startswith("__"):
                continue
            if "=" in s[: m.start()]:
                break  # an initialiser, not a prototype
            names.add(name)
            break
    return names


def module_of(filename):
    return os.path.splitext(os.path.basename(filename))[0]


def nm_symbols(obj):
    """(defined external symbols, undefined symbols) of an object file."""
    out = subprocess.run(["nm", "-P", "-g", obj], check=True, capture_output=True, text=True).stdout
    defined, undefined = set(), set()
    for line in out.splitlines():
        parts = line.split()
        if len(parts) < 2:
            continue
        name, kind = parts[0], parts[1]
        if kind == "U":
            undefined.add(name)
        else:  # code or data (a shared table is a dependency too)
            defined.add(name)
    return defined, undefined


def find_cycle(nodes, edges):
    """One cycle of the graph as a list of nodes (first == last), or None (depth-first search)."""
    colour = {n: 0 for n in nodes}  # 0 new, 1 on the path, 2 done
    path = []

    def visit(n):
        colour[n] = 1
        path.append(n)
        for m in sorted(edges.get(n, ())):
            if colour[m] == 1:
                return path[path.index(m):] + [m]
            if colour[m] == 0:
                found = visit(m)
                if found:
                    return found
        path.pop()
        colour[n] = 2
        return None

    for n in sorted(nodes):
        if colour[n] == 0:
            found = visit(n)
            if found:
                return found
    return None


def check(src, includes, cc="cc", verbose=False):
    """The broken rules (a list of lines) and a summary line."""
    files = sorted(f for f in os.listdir(src) if f.endswith((".c", ".h")))
    modules = sorted({module_of(f) for f in files})
    texts = {f: open(os.path.join(src, f), encoding="utf-8").read() for f in files}
    edges = {m: set() for m in modules}
    why = {}  # (a, b) -> the first reason for the edge
    problems = []

    def add(a, b, reason):
        if a != b:
            edges[a].add(b)
            why.setdefault((a, b), reason)

    for f in files:
        for inc in INCLUDE_RE.findall(texts[f]):
            if inc in texts:
                add(module_of(f), module_of(inc), f"{f} includes {inc}")

    defined_in, undefined = {}, {}
    with tempfile.TemporaryDirectory() as tmp:
        for f in files:
            if not f.endswith(".c"):
                continue
            obj = os.path.join(tmp, module_of(f) + ".o")
            cmd = [cc, "-std=c11", "-O0", "-pthread", "-c", os.path.join(src, f), "-o", obj, "-I", src]
            for d in includes:
                cmd += ["-I", d]
            r = subprocess.run(cmd, capture_output=True, text=True)
            if r.returncode:
                raise RuntimeError(f"{' '.join(cmd)} failed:\n{r.stderr}")
            d, u = nm_symbols(obj)
            undefined[module_of(f)] = u
            for s in d:
                if s in defined_in:
                    problems.append(f"{s} is defined in both {defined_in[s]}.c and {module_of(f)}.c")
                defined_in[s] = module_of(f)
    for m, syms in undefined.items():
        for s in sorted(syms):
            if s in defined_in:
                add(m, defined_in[s], f"{m}.c uses {s} of {defined_in[s]}.c")

    # rule 2: a header declares its own .c's functions only
    statics = static_macros(texts.values())
    for f in files:
        if not f.endswith(".h"):
            continue
        own = module_of(f)
        for name in sorted(declared_functions(texts[f], statics)):
            where = defined_in.get(name)
            if where is None and not name.startswith("StC_"):
                if own + ".c" not in texts:
                    problems.append(f"{f} declares {name} but has no {own}.c (a header of its own "
                                    f"holds types, macros and static inline functions only)")
                continue
            if where is not None and where != own:
                problems.append(f"{f} declares {name}, which {where}.c defines (each header declares "
                                f"its own .c only)")

    # rule 3: prefixes
    stems = sorted(modules, key=len, reverse=True)
    for s, m in sorted(defined_in.items()):
        if s.startswith("StC_"):
            continue
        owner = next((st for st in stems if s == st or s.startswith(st + "_")), None)
        if owner != m:
            problems.append(f"{s} is defined in {m}.c; its prefix says " +
                            (f"{owner}.c" if owner else f"no file (expected {m} or {m}_...)"))

    # rule 1: no cycle
    cycle = find_cycle(modules, edges)
    if cycle:
        steps = "; ".join(why[(a, b)] for a, b in zip(cycle, cycle[1:]))
        problems.append("cycle " + " -> ".join(cycle) + f" ({steps})")

    n_edges = sum(len(v) for v in edges.values())
    summary = f"{len(files)} files, {len(modules)} modules, {n_edges} dependencies, " \
              f"{len(defined_in)} external symbols"
    if verbose:
        for a in modules:
            for b in sorted(edges[a]):
                print(f"  {a} -> {b}: {why[(a, b)]}")
    return problems, summary


def main(argv=None):
    here = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("src", nargs="?", default=os.path.join(here, "csrc", "src"))
    ap.add_argument("--include", action="append", default=None,
                    help="more include folders (default csrc/include)")
    ap.add_argument("--cc", default=os.environ.get("CC", "cc"))
    ap.add_argument("--verbose", action="store_true", help="print every dependency and its reason")
    a = ap.parse_args(argv)
    includes = a.include if a.include is not None else [os.path.join(here, "csrc", "include")]
    try:
        problems, summary = check(a.src, includes, a.cc, a.verbose)
    except (RuntimeError, OSError, subprocess.CalledProcessError) as e:
        print(f"check_c_layout: {e}", file=sys.stderr)
        return 2
    for p in problems:
        print(p)
    print(("FAIL: " if problems else "OK: ") + summary + (f", {len(problems)} problems" if problems else
                                                          ", no cycle, every header its own file's"))
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
