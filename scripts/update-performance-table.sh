#!/usr/bin/env bash
# Measures every figure of docs/performance.md's current table (`vmsim bench --all`, a few
# minutes on an idle machine) and writes the table between its figures:begin / figures:end
# markers. A test (tests/app/bench_page_test.cc) checks that the page has every row.
#   scripts/update-performance-table.sh [VMSIM]      (default build/vmsim)
set -euo pipefail
cd "$(dirname "$0")/.."
bin=${1:-build/vmsim}
table=$("$bin" bench --all --repeat 10 --seconds 20)
/usr/bin/python3 - "$table" <<'PY'
import re, sys
table = sys.argv[1]
path = "docs/performance.md"
text = open(path).read()
new = re.sub(r"(<!-- figures:begin -->\n).*?(<!-- figures:end -->)", lambda m: m.group(1) + "\n" + table + "\n\n" + m.group(2), text, flags=re.S)
open(path, "w").write(new)
PY
