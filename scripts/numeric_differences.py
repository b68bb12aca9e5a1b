#!/usr/bin/env python3
"""numeric_differences.py OLD NEW: how far two log.csv / results.csv (same header) or two
summary.json files are apart, per column or key: the largest absolute and relative difference
and the first row where they differ. Used by check-identical-outputs.sh when a file differs;
standard library only."""
import csv
import json
import sys


def number(text):
    try:
        return float(text)
    except ValueError:
        return None


def relative(d, x, y):
    return d / max(abs(x), abs(y), 1e-300)


def compare_csv(a, b):
    ra, rb = list(csv.reader(open(a))), list(csv.reader(open(b)))
    if not ra or not rb or ra[0] != rb[0] or len(ra) != len(rb):
        print(f"  header or row count differ ({len(ra)} vs {len(rb)} lines)")
        return
    for j, name in enumerate(ra[0]):
        worst_abs = worst_rel = 0.0
        first = None
        for i in range(1, len(ra)):
            x, y = ra[i][j], rb[i][j]
            if x == y:
                continue
            first = first or (i + 1, x, y)
            fx, fy = number(x), number(y)
            if fx is None or fy is None:
                worst_abs = worst_rel = float("inf")
                continue
            d = abs(fx - fy)
            worst_abs, worst_rel = max(worst_abs, d), max(worst_rel, relative(d, fx, fy))
        if first:
            print(f"  {name}: max abs {worst_abs:.3g}, max rel {worst_rel:.3g} (first at line {first[0]}: {first[1]} -> {first[2]})")


def compare_json(x, y, path):
    if isinstance(x, dict) and isinstance(y, dict):
        for k in x:
            if k not in ("wall_time_s", "vmsim_version") and k in y:
                compare_json(x[k], y[k], f"{path}.{k}")
    elif isinstance(x, list) and isinstance(y, list):
        for i, (u, v) in enumerate(zip(x, y)):
            compare_json(u, v, f"{path}[{i}]")
    elif x != y:
        if isinstance(x, (int, float)) and isinstance(y, (int, float)):
            print(f"  {path}: {x} -> {y} (rel {relative(abs(x - y), x, y):.3g})")
        else:
            print(f"  {path}: {x} -> {y}")


def main():
    a, b = sys.argv[1], sys.argv[2]
    if a.endswith(".json"):
        compare_json(json.load(open(a)), json.load(open(b)), "")
    else:
        compare_csv(a, b)


if __name__ == "__main__":
    main()
