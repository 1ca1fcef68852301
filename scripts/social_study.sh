#!/usr/bin/env bash
# Issue 23's screen (docs/MODES.md, "Social terms that see the partition"): the shipped recipe
# (40 epochs, --rotate, calibrated on val, modes ordered) with each setting's social-term flags.
#   scripts/social_study.sh train SETTING SEED [SET]   train one run into runs/STUDY/SET-SETTING-sSEED/
#   scripts/social_study.sh measure [SET]              measure every finished run into docs/results/study23/,
#                                                      and copy its checkpoint to assets/models/study/
# Settings are judged on val; test is reported beside.
# STUDY (default study23) names the run folder runs/STUDY/ and the results folder docs/results/STUDY/;
# SETTINGS (default "default shared anchor") the settings `measure` reads.
set -euo pipefail
cd "$(dirname "$0")/.."
export OPENBLAS_NUM_THREADS=1 GLIBC_TUNABLES=glibc.malloc.hugetlb=1
# MODESCOPE names a frozen copy of the binary, so that a rebuild does not change a queue of runs midway.
ms=${MODESCOPE:-build/viewer/modescope}
data=assets/data/eth_ucy
study=${STUDY:-study23}
runs=runs/$study
out=docs/results/$study
settings=${SETTINGS:-default shared anchor}

flags_of() {
  case "$1" in
    # The shipped recipe as it stands (the paper's term), the baseline every setting is judged against.
    default) echo "" ;;
    # Z shared by all modes, the term's gradient stopped at Z, soft memberships, balanced.
    shared) echo "--social-feature shared --social-membership soft --social-detach --balance 1" ;;
    # The same, with the memberships pulled towards the reference partition in the first 10 epochs.
    anchor) echo "--social-feature shared --social-membership soft --social-detach --balance 1 --anchor 1 --anchor-epochs 10" ;;
    # Issue 34's screen: the anchor with the reference partition in the agent's own frame (docs/MODES.md).
    anchor-agent) echo "--social-feature shared --social-membership soft --social-detach --balance 1 --anchor 1 --anchor-epochs 10 --reference-frame agent" ;;
    # Issue 34's next screen: the same, with the network's edge features in the agent's frame too.
    anchor-agent-edges) echo "--social-feature shared --social-membership soft --social-detach --balance 1 --anchor 1 --anchor-epochs 10 --reference-frame agent --edge-frame agent" ;;
    # Issue 35's screen (docs/RESULTS.md, "Forecasts worth drawing"): the mixture over deviations from
    # constant velocity; and with the rollout term, the epoch chosen by best-of-K and single ADE together.
    cv) echo "--offset-base cv" ;;
    cv-rollout) echo "--offset-base cv --rollout 1 --select-by mix" ;;
    # The same training kept at its best single-forecast epoch on val (cv-rollout's mix picked epoch 1
    # or 2 on seed 1, docs/RESULTS.md).
    cv-rollout-single) echo "--offset-base cv --rollout 1 --select-by single" ;;
    # Issue 45's screen (docs/MODES.md, "Modes that do something"), on top of cv-rollout-single: one mode
    # that adds nothing; and with the contrastive social term after Social-NCE (its weight our choice, the
    # rollout term's; its temperature, horizon, radius and noise the paper's defaults).
    null) echo "--offset-base cv --rollout 1 --select-by single --null-mode" ;;
    null-nce) echo "--offset-base cv --rollout 1 --select-by single --null-mode --social-nce 1" ;;
    # After seed 1 of null left the null mode empty: NRI's sparsity prior on it (docs/MODEL.md, "The null mode").
    null-prior) echo "--offset-base cv --rollout 1 --select-by single --null-mode --null-prior 0.9" ;;
    null-prior-nce) echo "--offset-base cv --rollout 1 --select-by single --null-mode --null-prior 0.9 --social-nce 1" ;;
    # Both of those put every edge in the null mode by epoch 10 (docs/MODES.md): the prior at 1/20 of its weight,
    # about NRI's balance, whose KL comes once per edge against a likelihood summed over ~20 steps.
    null-prior-w005) echo "--offset-base cv --rollout 1 --select-by single --null-mode --null-prior 0.9 --null-prior-weight 0.05" ;;
    null-prior-w005-nce) echo "--offset-base cv --rollout 1 --select-by single --null-mode --null-prior 0.9 --null-prior-weight 0.05 --social-nce 1" ;;
    null-g2) echo "--offset-base cv --rollout 1 --select-by single --null-mode --modes 2" ;;
    null-g4) echo "--offset-base cv --rollout 1 --select-by single --null-mode --modes 4" ;;
    null-nce-g2) echo "--offset-base cv --rollout 1 --select-by single --null-mode --social-nce 1 --modes 2" ;;
    null-nce-g4) echo "--offset-base cv --rollout 1 --select-by single --null-mode --social-nce 1 --modes 4" ;;
    *) echo "social_study.sh: unknown setting '$1' (default, shared, anchor, anchor-agent, anchor-agent-edges, cv, cv-rollout, cv-rollout-single, null, null-nce, null-prior, null-prior-nce, null-prior-w005, null-prior-w005-nce, null-g2, null-g4, null-nce-g2, null-nce-g4)" >&2; exit 2 ;;
  esac
}

if [ "${1:-}" = train ]; then
  setting=$2 seed=$3 set=${4:-zara1}
  flags=$(flags_of "$setting")
  name=$set-$setting-s$seed dir=$runs/$set-$setting-s$seed
  # Done already (a study run again, scripts/study.sh): nothing to do.
  if [ -f "$dir/ordered.pt" ]; then echo "$name: trained already"; exit 0; fi
  mkdir -p "$runs"
  # --resume starts afresh where there is no checkpoint yet.
  # shellcheck disable=SC2086  # flags are words
  $ms train --set "$set" --epochs 40 --seed "$seed" --rotate $flags --out "$dir" --resume 2>> "$runs/$name.train.err"
  $ms calibrate --model "$dir/best.pt" --set "$set" --out "$dir/calibrated.pt" --json > "$dir/calibrate.json"
  # A null mode's order reads each mode's effects: every 5th window of the training split is plenty.
  stride=1; case "$setting" in null*) stride=5 ;; esac
  $ms order-modes --model "$dir/calibrated.pt" --stride $stride --json --out "$dir/ordered.pt" > "$dir/order.json" 2> /dev/null
  echo "$name: trained"
  exit 0
fi

[ "${1:-}" = measure ] || { echo "usage: social_study.sh train SETTING SEED [SET] | measure [SET]" >&2; exit 2; }
set=${2:-zara1}
mkdir -p "$out" assets/models/study
# One run (or the shipped model): eval with every single forecast, stats (association), rate-check, on val and test.
measure() {  # measure NAME CHECKPOINT
  local name=$1 ckpt=$2
  [ "$out/$name.test-association.json" -nt "$ckpt" ] && return 0
  for split in val test; do
    $ms eval --model "$ckpt" --set "$set" --split "$split" --k 20 --single all --out "$out/$name.$split.json" > /dev/null
    $ms stats --data "$data/$set/$split" --model "$ckpt" --out "$runs/stats-$name-$split" 2> /dev/null
    cp "$runs/stats-$name-$split/association.json" "$out/$name.$split-association.json"
    cp "$runs/stats-$name-$split/scenario_modes.csv" "$out/$name.$split-scenario_modes.csv"
  done
  $ms rate-check --model "$ckpt" --data "$data/$set/val" --json --out "$out/$name.val-rate-check.json" > /dev/null
}
measure "$set-shipped" "assets/models/$set-v1.pt"
for setting in $settings; do
  models=()
  for seed in 1 2 3; do
    name=$set-$setting-s$seed dir=$runs/$name ckpt=assets/models/study/$set-$setting-s$seed.pt
    # A finished run is copied in; a run finished on another machine is read from its committed checkpoint.
    if [ -f "$dir/ordered.pt" ]; then
      # -p: the copy keeps the run's time, so that a run measured before is not measured again.
      cp -p "$dir/ordered.pt" "$ckpt"
      cp -p "$dir/train.log" "assets/models/study/$name.train.log"
    fi
    [ -f "$ckpt" ] || continue
    # A committed checkpoint counts for this study only if this study's run made it (its recorded
    # command wrote runs/STUDY/NAME): the same file name holds an earlier study's run until then.
    made_by=$($ms info "$ckpt" --json | /usr/bin/python3 -c 'import json,sys; print(json.load(sys.stdin)["training"]["command"])')
    case "$made_by" in
      *"--out $runs/$name"*) ;;
      *) echo "social study: $ckpt is not this study's run yet ($made_by); skipped" >&2; continue ;;
    esac
    measure "$name" "$ckpt"
    models+=(--model "$ckpt")
  done
  [ ${#models[@]} -ge 4 ] || continue  # two runs at least (two words each)
  # The seeds against each other and against the reference partition with seeds 1-3.
  for split in val test; do
    $ms agree "${models[@]}" --data "$data/$set/$split" --reference "$data/$set/train" \
      --reference-seed 1 --reference-seed 2 --reference-seed 3 --json --out "$out/agree-$set-$setting-$split.json" > /dev/null 2>&1
  done
done
# The reference partition itself: its association with the scenarios (seed 1), as a modes table.
for split in val test; do
  f=$out/$set-reference-s1.$split-association.json
  [ -f "$f" ] && continue
  $ms modes --data "$data/$set/$split" --reference "$data/$set/train" --reference-seed 1 \
    --out "$runs/$set-reference-s1-$split.csv" 2> /dev/null
  $ms stats --modes "$runs/$set-reference-s1-$split.csv" --out "$runs/stats-$set-reference-s1-$split" 2> /dev/null
  cp "$runs/stats-$set-reference-s1-$split/association.json" "$f"
done
# The shipped model against the reference (the default recipe's place beside it).
for split in val test; do
  $ms agree --model "assets/models/$set-v1.pt" --data "$data/$set/$split" --reference "$data/$set/train" \
    --reference-seed 1 --reference-seed 2 --reference-seed 3 --json --out "$out/agree-$set-shipped-reference-$split.json" > /dev/null 2>&1
done
echo "social study: -> $out/"
