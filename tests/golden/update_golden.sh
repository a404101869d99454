#!/usr/bin/env bash
# Regenerates tests/golden/data/NAME.json, the golden summaries that tests/golden/golden_summary_test.cpp
# compares with, from the built command line: for every scenario `leeway scenarios` lists,
# `leeway run NAME --out DIR` and DIR/summary.json copied as it is. Goldens of scenarios that are
# no longer built in are removed.
#
# Run it only after a deliberate change of behaviour (physics, a controller, a built-in scenario,
# the summary's format), and say in the commit why the numbers moved; `git diff tests/golden/data`
# shows by how much. A change that was meant to leave behaviour alone must pass the test without it.
#
#   tests/golden/update_golden.sh [path/to/leeway]     (default: build/leeway)
set -euo pipefail
cd "$(dirname "$0")/../.."
leeway="${1:-build/leeway}"
data=tests/golden/data
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
mkdir -p "$data"
names="$("$leeway" scenarios)"
for name in $names; do
  # exit code 3 (a run that went bad) still writes the summary: keep it, its status is guarded too
  "$leeway" run "$name" --out "$tmp/$name" >/dev/null || [ $? -eq 3 ]
  cp "$tmp/$name/summary.json" "$data/$name.json"
  echo "wrote $data/$name.json"
done
for f in "$data"/*.json; do
  name="$(basename "$f" .json)"
  if ! grep -qx "$name" <<<"$names"; then
    rm "$f"
    echo "removed $f ($name is no longer built in)"
  fi
done
