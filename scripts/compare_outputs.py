#!/usr/bin/env python3
"""compare_outputs.py OLD NEW [--rel R] [--abs A] [--allow-added]

Whether two vmsim outputs of the same kind agree number by number: log.csv / results.csv /
timing-free CSV (same header, same rows), summary.json / sweep.json, or a Markdown report.
Two numbers agree when |a - b| <= max(A, R max(|a|, |b|)) (defaults R = 1e-9, A = 1e-12);
text must be equal. In a Markdown report a number printed with few digits may also differ by
one unit of its last printed digit (a rounding flip of values that agree to R).
--allow-added: NEW may have columns / keys OLD lacks (listed, not compared); every column /
key of OLD must be in NEW and agree. Lists of entries with distinct names (summary.json's
`columns`) are then matched by name, so NEW's may hold more.
Ignored everywhere: wall_time_s, vmsim_version (they differ between runs / builds).
Prints each disagreement (first row, largest absolute and relative difference per column or
key) and the largest relative difference seen; exit 0 when all agree, 1 otherwise, 2 on bad use.
Standard library only.
"""
import csv
import json
import math
import re
import sys

IGNORED_KEYS = {"wall_time_s", "vmsim_version"}


class Tolerance:
    def __init__(self, rel, abs_):
        self.rel, self.abs = rel, abs_
        self.worst_rel = 0.0

    def agree(self, x, y, slack=0.0):
        if x == y or (math.isnan(x) and math.isnan(y)):
            return True
        if math.isinf(x) or math.isinf(y):
            return False
        d = abs(x - y)
        scale = max(abs(x), abs(y))
        if scale > 0 and d > self.abs:  # below the absolute floor a ratio means nothing
            self.worst_rel = max(self.worst_rel, d / scale)
        return d <= max(self.abs, self.rel * scale, slack)


def number(text):
    try:
        v = float(text)
    except (TypeError, ValueError):
        return None
    return v


def read_csv(path):
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    if not rows:
        return [], []
    return rows[0], rows[1:]


def compare_csv(a, b, tol, allow_added, report):
    ha, ra = read_csv(a)
    hb, rb = read_csv(b)
    if len(ra) != len(rb):
        report(f"row count {len(ra)} (old) vs {len(rb)} (new)")
        return
    missing = [c for c in ha if c not in hb]
    added = [c for c in hb if c not in ha]
    if missing:
        report("columns missing in new: " + " ".join(missing))
    if added and not allow_added:
        report("columns added in new: " + " ".join(added))
    elif added:
        print("  added columns: " + " ".join(added))
    if not allow_added and ha != hb and not missing and not added:
        report("column order differs")
    index_b = {c: j for j, c in enumerate(hb)}
    for j, name in enumerate(ha):
        if name not in index_b:
            continue
        k = index_b[name]
        first, worst_abs = None, 0.0
        for i in range(len(ra)):
            x, y = ra[i][j] if j < len(ra[i]) else "", rb[i][k] if k < len(rb[i]) else ""
            if x == y:
                continue
            fx, fy = number(x), number(y)
            if fx is None or fy is None or not tol.agree(fx, fy):
                first = first or (i + 2, x, y)
                if fx is not None and fy is not None:
                    worst_abs = max(worst_abs, abs(fx - fy))
                else:
                    worst_abs = math.inf
        if first:
            report(f"{name}: first at line {first[0]}: {first[1]} -> {first[2]} (max abs {worst_abs:.3g})")


def named_items(items):
    """A list of {name: ..., ...} entries with distinct names (matched by name, not position)."""
    names = [v.get("name") for v in items if isinstance(v, dict)]
    return len(names) == len(items) and None not in names and len(set(names)) == len(names)


def compare_json(x, y, path, tol, allow_added, report):
    if isinstance(x, dict) and isinstance(y, dict):
        for k in x:
            if k in IGNORED_KEYS:
                continue
            if k not in y:
                report(f"{path}.{k}: missing in new")
                continue
            compare_json(x[k], y[k], f"{path}.{k}", tol, allow_added, report)
        added = [k for k in y if k not in x and k not in IGNORED_KEYS]
        if added and not allow_added:
            report(f"{path}: keys added in new: {' '.join(added)}")
    elif isinstance(x, list) and isinstance(y, list):
        if allow_added and named_items(x) and named_items(y):  # e.g. summary.json's columns
            by_name = {v["name"]: v for v in y}
            for u in x:
                if u["name"] not in by_name:
                    report(f"{path}[{u['name']}]: missing in new")
                else:
                    compare_json(u, by_name[u["name"]], f"{path}[{u['name']}]", tol, allow_added, report)
            return
        if len(x) != len(y):
            report(f"{path}: {len(x)} items (old) vs {len(y)} (new)")
            return
        for i, (u, v) in enumerate(zip(x, y)):
            compare_json(u, v, f"{path}[{i}]", tol, allow_added, report)
    elif isinstance(x, (int, float)) and isinstance(y, (int, float)) and not isinstance(x, bool):
        if not tol.agree(float(x), float(y)):
            report(f"{path}: {x} -> {y}")
    elif x != y:
        report(f"{path}: {x!r} -> {y!r}")


NUMBER = re.compile(r"[-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?")


def last_digit_unit(text):
    """One unit of the last printed digit of a number's text (0.0123 -> 1e-4)."""
    mantissa, _, exponent = text.lower().partition("e")
    decimals = len(mantissa.split(".")[1]) if "." in mantissa else 0
    return 10.0 ** (-decimals + (int(exponent) if exponent else 0))


def compare_text(a, b, tol, report):
    la, lb = open(a).read().splitlines(), open(b).read().splitlines()
    if len(la) != len(lb):
        report(f"{len(la)} lines (old) vs {len(lb)} (new)")
        return
    for i, (x, y) in enumerate(zip(la, lb)):
        if x == y:
            continue
        if NUMBER.sub("#", x) != NUMBER.sub("#", y):
            report(f"line {i + 1}: {x!r} -> {y!r}")
            continue
        for u, v in zip(NUMBER.findall(x), NUMBER.findall(y)):
            slack = max(last_digit_unit(u), last_digit_unit(v)) * 1.000001
            if not tol.agree(float(u), float(v), slack):
                report(f"line {i + 1}: {u} -> {v}")


def main(argv):
    args = [a for a in argv if not a.startswith("--")]
    rel, abs_ = 1e-9, 1e-12
    allow_added = "--allow-added" in argv
    for i, a in enumerate(argv):
        if a == "--rel":
            rel = float(argv[i + 1])
        if a == "--abs":
            abs_ = float(argv[i + 1])
    args = [a for a in args if number(a) is None]
    if len(args) != 2:
        print(__doc__, file=sys.stderr)
        return 2
    old, new = args
    tol = Tolerance(rel, abs_)
    problems = []

    def report(text):
        problems.append(text)
        if len(problems) <= 40:
            print("  " + text)

    if old.endswith(".json"):
        compare_json(json.load(open(old)), json.load(open(new)), "", tol, allow_added, report)
    elif old.endswith(".csv"):
        compare_csv(old, new, tol, allow_added, report)
    else:
        compare_text(old, new, tol, report)
    if tol.worst_rel > 0:
        print(f"  largest relative difference: {tol.worst_rel:.3g}")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
