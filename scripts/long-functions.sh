#!/usr/bin/env bash
# Lists the functions longer than LIMIT lines (default 80) under the given folders, lambdas
# included: a lambda counts as a function of its own and also inside the function that holds
# it, so that one must be short too. Lines as Universal Ctags counts them (from the line of
# the name to the closing brace, both included), one per line: LINES PATH:LINE NAME (a
# lambda's name is ctags' __anon...), sorted by path and line.
# Usage: scripts/long-functions.sh [--limit N] [FOLDER...]
#   default folders: app core sim sweep render bench python, relative to the repository root; given
#   folders are relative to the current directory.
# Exit 0 when there is none, 1 when there are (each listed), 2 on bad use, 77 when Universal
# Ctags with JSON output is not installed (a test can skip on 77).
set -uo pipefail
limit=80
if [[ $# -ge 2 && $1 == --limit ]]; then
  limit=$2
  shift 2
fi
if ! [[ $limit =~ ^[1-9][0-9]*$ ]]; then
  echo "usage: $0 [--limit N] [FOLDER...] (N a positive whole number)" >&2
  exit 2
fi
if [[ $# -eq 0 ]]; then
  cd "$(dirname "$0")/.." || exit 2
  set -- app core sim sweep render bench python
fi
for dir in "$@"; do
  if [[ ! -e $dir ]]; then
    echo "$0: '$dir' does not exist" >&2
    exit 2
  fi
done
if ! ctags --version 2>/dev/null | grep -q 'Universal Ctags' || ! ctags --list-features 2>/dev/null | grep -q json; then
  echo "$0: needs Universal Ctags built with JSON output (Debian package universal-ctags)" >&2
  exit 77
fi
tags=$(ctags -R --languages=C++ --kinds-C++=f --fields=+ne --output-format=json -f - "$@" 2>/dev/null) || {
  echo "$0: ctags failed on: $*" >&2
  exit 2
}
python3 -c '
import json, sys
limit = int(sys.argv[1])
long = []
for line in sys.stdin:
    t = json.loads(line)
    if t.get("_type", "tag") == "tag" and "end" in t and t["end"] - t["line"] + 1 > limit:
        long.append((t["path"], t["line"], t["end"] - t["line"] + 1, t["name"]))
for path, line, n, name in sorted(long):
    print(n, path + ":" + str(line), name)
print("functions over %d lines: %d" % (limit, len(long)))
sys.exit(1 if long else 0)' "$limit" <<< "$tags"
