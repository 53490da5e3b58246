#!/usr/bin/env bash
# Whole-system evaluation (issue 5's protocol): for each utterance-holdout seed, the CSV
# sentences of that split's test set, grounded with referring expressions of the held-out half
# of the city landmark databases (never seen by the RER tagger), translated by the pipeline with
# the lifted model trained on that split's training set only, scored by `eval grounded` (RER,
# REG, whole-system accuracy = grounded formula equivalent to gold).
# Usage: scripts/eval-system.sh [OUT_DIR] [SEEDS...]   (default: build/eval-system, all 5 seeds)
set -euo pipefail
cd "$(dirname "$0")/.."
out="${1:-build/eval-system}"
shift || true
seeds=("$@")
[ ${#seeds[@]} -gt 0 ] || seeds=(0 1 2 42 111)
bin=./build/lang2ltl
mkdir -p "$out"
printf '| split | commands | RER %% | REG %% (all gold spans) | REG %% (spans found) | whole-system %% | syntax errors | no formula |\n|---|---:|---:|---:|---:|---:|---:|---:|\n' > "$out/summary.md"
for s in "${seeds[@]}"; do
  split="utt_0.2_$s"
  $bin data ground --cities held-out --sentences "$split" -o "$out/$split.gold.jsonl"
  $bin translate --batch "$out/$split.gold.jsonl" --split "$split" > "$out/$split.out.jsonl"
  $bin eval grounded "$out/$split.gold.jsonl" --predictions "$out/$split.out.jsonl" > "$out/$split.md"
  # the totals row of the report: "| commands | RER | ... |"
  echo "| $split $(sed -n 5p "$out/$split.md")" >> "$out/summary.md"
done
cat "$out/summary.md"
