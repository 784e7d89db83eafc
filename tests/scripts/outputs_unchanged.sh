#!/usr/bin/env bash
# Checks that a change leaves every shipped scenario's outputs byte for byte
# as they were: runs each scenario (its own seed) with the uavtb of a base
# commit and with this tree's build, and compares report.json and
# timeseries.csv. This tree's runs fly `navigation: {model: truth}` (the
# vehicles know their own state exactly, as before the navigation seam).
#
#   tests/scripts/outputs_unchanged.sh BASE_REF [SCENARIO.yaml ...]
#
# BASE_REF is built once in a worktree under ${UAVTB_BASE_DIR:-/tmp/uavtb-base}
# (kept between calls, rebuilt when the ref moves); BASE_BIN=path/to/uavtb
# uses an existing binary of the base instead, and BASE_OUT=DIR keeps the
# base's outputs in DIR/<scenario> and reuses them on the next call. Exit 0:
# all identical, 1: a difference (listed), 2: usage.
set -euo pipefail
cd "$(dirname "$0")/../.."
top=$(pwd)

[ $# -ge 1 ] || { sed -n 2,15p "$0" >&2; exit 2; }
base_ref=$1; shift
scenarios=("$@")
[ ${#scenarios[@]} -gt 0 ] || scenarios=(scenarios/*.yaml)

new_bin=$top/build/bin/uavtb
[ -x "$new_bin" ] || { echo "outputs_unchanged: build this tree first (bash bootstrap.sh build)" >&2; exit 2; }

if [ -z "${BASE_BIN:-}" ]; then
  base_dir=${UAVTB_BASE_DIR:-/tmp/uavtb-base}
  sha=$(git rev-parse --verify "$base_ref^{commit}") || exit 2
  if [ ! -d "$base_dir/src" ] || [ "$(git -C "$base_dir/src" rev-parse HEAD 2>/dev/null)" != "$sha" ]; then
    rm -rf "$base_dir/src"
    git worktree prune
    git worktree add --detach "$base_dir/src" "$sha" >/dev/null
  fi
  cmake -S "$base_dir/src" -B "$base_dir/build" -DCMAKE_BUILD_TYPE=Release \
        -DUAVTB_BUILD_TESTS=OFF -DUAVTB_BUILD_BENCH=OFF >/dev/null
  cmake --build "$base_dir/build" --target uavtb -j "$(nproc)" >/dev/null
  BASE_BIN=$base_dir/build/bin/uavtb
fi

work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
failed=0
for s in "${scenarios[@]}"; do
  name=$(basename "$s" .yaml)
  base_out=${BASE_OUT:-$work/base}/$name
  if [ -z "${BASE_OUT:-}" ] || [ ! -f "$base_out/report.json" ]; then
    "$BASE_BIN" run "$s" --out "$base_out" --no-video --no-plots -q >/dev/null 2>&1 || true
  fi
  "$new_bin" run "$s" --set navigation.model=truth --out "$work/new/$name" --no-video --no-plots -q \
    >/dev/null 2>&1 || true
  for f in report.json timeseries.csv; do
    if [ ! -f "$base_out/$f" ]; then
      echo "DIFF $name/$f: the base wrote none"; failed=1
    elif ! cmp -s "$base_out/$f" "$work/new/$name/$f"; then
      echo "DIFF $name/$f"; failed=1
      diff <(head -c 200000 "$base_out/$f") <(head -c 200000 "$work/new/$name/$f") | head -n 10 || true
    else
      echo "same $name/$f"
    fi
  done
done
exit $failed
