#!/usr/bin/env bash
# Regenerates the config reference in README.md from the schema (`vmsim schema`).
# A test (tests/app/readme_test.cc) fails when the README is out of date.
set -euo pipefail
cd "$(dirname "$0")/.."
bin=${1:-build/vmsim}
table=$("$bin" schema)
python3 - "$table" <<'PY'
import sys, re
table = sys.argv[1]
text = open("README.md").read()
new = re.sub(r"(<!-- schema:begin -->\n).*?(<!-- schema:end -->)", lambda m: m.group(1) + table + "\n" + m.group(2), text, flags=re.S)
open("README.md.tmp", "w").write(new)
PY
mv README.md.tmp README.md
