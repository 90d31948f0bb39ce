#!/usr/bin/env bash
# The planner's closed loop, as the README reports it: generate
# scenarios/plan.yaml (seed 1), train agosf-3, agvfh and vfh-contact+action
# on it, plan-eval each on seed 2 (TRIALS scenes, every goal), then the
# objects never seen in training: for each of the six, train agosf-3 without
# it and plan-eval on its scenes only. Prints the tables; WORK keeps every
# plan-eval folder (plan-eval.csv, plan-eval-trials.csv, plan-eval.png).
#
#   tools/scripts/bench/plan_eval.sh [TRIALS=100] [UNSEEN_TRIALS=50] [WORK=mktemp]
set -euo pipefail
here=$(cd "$(dirname "$0")/../../.." && pwd)
agpush=${AGPUSH:-$here/build/tools/agpush}  # AGPUSH: another binary (e.g. a copy while rebuilding)
trials=${1:-100}
unseen_trials=${2:-50}
work=${3:-$(mktemp -d /tmp/agpush-plan-eval.XXXXXX)}
scenario=$here/scenarios/plan.yaml
mkdir -p "$work"
cache=$work/cache
[ -f "$work/plan/samples.csv" ] && [ -f "$work/plan/.complete" ] ||
  { "$agpush" generate "$scenario" --out "$work/plan" --no-depth 2>"$work/generate.log" && touch "$work/plan/.complete"; }

# goal rows of one plan-eval.csv for object "all": rate [lo, hi] columns.
table() {
  awk -F, -v d="$2" 'NR > 1 && $2 == "all" && $1 != "mean" {
      given = $14 == "" ? "-" : sprintf("%.3f [%.3f, %.3f]", $14, $15, $16)
      printf "%-20s %-13s %4d  %.3f [%.3f, %.3f]  %.3f [%.3f, %.3f]  %.3f  %s\n",
             d, $1, $3, $4, $5, $6, $7, $8, $9, $10, given }
    NR > 1 && $2 == "all" && $1 == "mean" {
      printf "%-20s %-13s %4d  %.3f                 %.3f                 %.3f  %.3f\n", d, "mean", $3, $4, $7, $10, $14 }' "$1"
}

printf '%-20s %-13s %4s  %-22s %-22s %-6s %-22s\n' descriptor goal n "planned [95% CI]" "random [95% CI]" oracle \
  "planned | oracle [CI]"
for d in agosf-3 agvfh vfh-contact+action; do
  model=$work/$d.agmodel
  [ -f "$model" ] || "$agpush" train --dataset "$work/plan" --descriptor "$d" --out "$model" --cache "$cache" 2>>"$work/train.log"
  "$agpush" plan-eval "$scenario" --model "$model" --goal all --trials "$trials" --seed 2 --out "$work/eval-$d" \
    >/dev/null 2>"$work/eval-$d.log"
  table "$work/eval-$d/plan-eval.csv" "$d"
  grep -o 'per scene.*' "$work/eval-$d.log" | sed "s/^/    $d: /"
done

echo
echo "objects not seen in training (agosf-3 trained without the object, $unseen_trials scenes of it):"
printf '%-20s %-13s %4s  %-22s %-22s %-6s %-22s\n' object goal n "planned [95% CI]" "random [95% CI]" oracle \
  "planned | oracle [CI]"
for o in cookie_pack marshmallow_box biscuit_box book yoghurt_bottle coffee_cup; do
  model=$work/without-$o.agmodel
  [ -f "$model" ] || "$agpush" train --dataset "$work/plan" --descriptor agosf-3 --exclude-object "$o" --out "$model" \
    --cache "$cache" 2>>"$work/train.log"
  "$agpush" plan-eval "$scenario" --model "$model" --goal all --trials "$unseen_trials" --seed 2 --object "$o" \
    --allow-unseen --out "$work/unseen-$o" >/dev/null 2>"$work/unseen-$o.log"
  table "$work/unseen-$o/plan-eval.csv" "$o"
done
echo "work folder: $work"
