#!/usr/bin/env bash
# Runs the same set of leeway commands with two binaries and reports every output file that
# differs: the check that a change which should not move the physics leaves every byte alone.
# usage: scripts/compare_outputs.sh OLD_LEEWAY NEW_LEEWAY [WORK_DIR]
set -euo pipefail
old=$1 new=$2 work=${3:-$(mktemp -d)}

capture() {  # BINARY DIR
  local b=$1 o=$2
  rm -rf "$o" && mkdir -p "$o"
  for s in $("$b" scenarios); do
    "$b" run "$s" --out "$o/$s" > "$o/$s.stdout" 2>&1 || echo "rc=$?" >> "$o/$s.stdout"
  done
  "$b" run close_hauled_pd --set wind.speed_10m_mps=40 --set initial.roll_deg=70 --set run.duration_s=60 \
    --set run.metrics_from_s=0 --out "$o/capsize" > "$o/capsize.stdout" 2>&1 || echo "rc=$?" >> "$o/capsize.stdout"
  "$b" run course_control --set current.speed_mps=0.5 --set current.toward_deg=90 --set run.dt_s=0.005 \
    --set run.control_dt_s=0.05 --set run.record_dt_s=0.05 --out "$o/current" > "$o/current.stdout" 2>&1
  "$b" run position_keeping --set run.record_dt_s=0.3 --set run.control_dt_s=0.2 --out "$o/pk" > "$o/pk.stdout" 2>&1
  "$b" run close_hauled_pd --set wind.speed_10m_mps=14 --set run.duration_s=300 --out "$o/strong" > "$o/strong.stdout" 2>&1 || true
  "$b" sweep course_control --vary run.seed=1,2 --vary wind.from_deg=300,320 --set run.duration_s=50 \
    --out "$o/sweep" > "$o/sweep.stdout" 2>&1
  "$b" reproduce --out "$o/repro" > "$o/repro.stdout" 2>&1 || echo "rc=$?" >> "$o/repro.stdout"
  find "$o" -name '*.png' -delete  # gnuplot's PNGs carry no data of their own
}

capture "$old" "$work/old"
capture "$new" "$work/new"
# Output paths appear in messages and gnuplot scripts: compare with them masked.
differ=0
while IFS= read -r f; do
  if ! cmp -s <(sed "s#$work/old#OUT#g" "$work/old/$f") <(sed "s#$work/new#OUT#g" "$work/new/$f" 2>/dev/null); then
    echo "differs: $f"
    differ=1
  fi
done < <(cd "$work/old" && find . -type f | sort)
[ "$(cd "$work/old" && find . -type f | wc -l)" = "$(cd "$work/new" && find . -type f | wc -l)" ] || { echo "the file lists differ"; differ=1; }
[ $differ = 0 ] && echo "identical: every output of both binaries ($work)"
exit $differ
