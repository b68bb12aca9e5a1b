#!/usr/bin/env python3
"""Compares two outputs of vmsim where the new one renamed or added columns on purpose.

  compare_shared_columns.py log OLD.csv NEW.csv [RENAMES]   every column of OLD (renamed) is in
      NEW with the same text in every row, and the row counts agree; prints the renamed and
      added columns.
  compare_shared_columns.py summary OLD.json NEW.json   every key of OLD but wall_time_s and
      vmsim_version has the same value in NEW; prints the added keys.
  compare_shared_columns.py results OLD.csv NEW.csv      results.csv cell by cell, where an old
      'nan' may read '' (the one representation of "not settled", issue 13).
RENAMES: lines "OLD_NAME NEW_NAME [if COLUMN]" (the rename applies when the old header has
COLUMN; '#' starts a comment). Exit 0 when equal, 1 on a difference (printed).
"""
import csv
import json
import sys


def read_csv(path):
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    return rows[0], rows[1:]


def renames(path, header):
    out = {}
    if not path:
        return out
    for line in open(path):
        words = line.split("#")[0].split()
        if not words:
            continue
        old, new = words[0], words[1]
        if len(words) == 4 and words[2] == "if" and words[3] not in header:
            continue
        out[old] = new
    return out


def compare_log(old, new, rename_file):
    ho, ro = read_csv(old)
    hn, rn = read_csv(new)
    bad = []
    if len(ro) != len(rn):
        bad.append(f"{len(ro)} rows (old) vs {len(rn)} (new)")
    ren = renames(rename_file, ho)
    index = {n: i for i, n in enumerate(hn)}
    for i, name in enumerate(ho):
        target = ren.get(name, name)
        if target not in index:
            bad.append(f"column {name} (as {target}) missing in the new log")
            continue
        j = index[target]
        for k, (a, b) in enumerate(zip(ro, rn)):
            if a[i] != b[j]:
                bad.append(f"column {name}: row {k + 1}: {a[i]} (old) vs {b[j]} (new)")
                break
    kept = {ren.get(n, n) for n in ho}
    print("  renamed:", " ".join(f"{o}->{n}" for o, n in ren.items() if o in ho) or "-")
    print("  added:", " ".join(n for n in hn if n not in kept) or "-")
    return bad


def compare_summary(old, new):
    so, sn = json.load(open(old)), json.load(open(new))
    bad = [f"{k}: {so[k]!r} (old) vs {sn.get(k, '<missing>')!r} (new)"
           for k in so if k not in ("wall_time_s", "vmsim_version") and sn.get(k, object()) != so[k]]
    print("  summary added:", " ".join(k for k in sn if k not in so) or "-")
    return bad


def compare_results(old, new):
    ho, ro = read_csv(old)
    hn, rn = read_csv(new)
    bad = [] if ho == hn and len(ro) == len(rn) else ["header or row count differs"]
    for k, (a, b) in enumerate(zip(ro, rn)):
        for i, (x, y) in enumerate(zip(a, b)):
            if x != y and not (x == "nan" and y == ""):
                bad.append(f"row {k + 1} {ho[i]}: {x} (old) vs {y} (new)")
    return bad


def main(argv):
    kind = argv[1]
    if kind == "log":
        bad = compare_log(argv[2], argv[3], argv[4] if len(argv) > 4 else None)
    elif kind == "summary":
        bad = compare_summary(argv[2], argv[3])
    else:
        bad = compare_results(argv[2], argv[3])
    for b in bad:
        print("  " + b)
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
