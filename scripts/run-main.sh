#!/usr/bin/env bash
# Quick start: install what is missing, build the release preset and run the main job
# (LEGSIM_MAIN_JOB picks another input, e.g. uva-5d). The main job stays the bar-impact example
# until the lower-leg scenarios run through their impact (README, "The lower-leg model"). A result
# that is newer than the program and the data is not recomputed (pass any option to force a run).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh
cmake --preset release >/dev/null
cmake --build --preset release --target legsim
main_job="${LEGSIM_MAIN_JOB:-examples/bar-impact.yaml}"
exe=build/release/src/app/legsim
name="$(basename "${main_job%.*}")"
summary="results/${name}/summary.json"
if [ $# -eq 0 ] && [ -f "$summary" ] && [ "$summary" -nt "$exe" ] &&
  [ -z "$(find data examples -newer "$summary" -print -quit)" ] && grep -q '"status": "ok"' "$summary"; then
  echo "run-main: results/${name} is up to date (delete it or pass an option to rerun)"
  exit 0
fi
exec "$exe" run "$main_job" "$@"
