#!/usr/bin/env bash
# The utterance holdout with the commas people typed: for each utterance-holdout seed, the test
# set's commands taken from the punctuated CSV (`data split --punctuated`), translated by that
# split's shipped model as a whole (--clause-margin 0) and with the default clause-by-clause
# reading, scored by equivalence with the gold formula. The shared test sets carry no
# punctuation, so this is where reading clause by clause can win or lose anything.
# Usage: scripts/eval-punctuated.sh [OUT_DIR] [SEEDS...]   (default: build/eval-punctuated, all 5)
set -euo pipefail
cd "$(dirname "$0")/.."
out="${1:-build/eval-punctuated}"
shift || true
seeds=("$@")
[ ${#seeds[@]} -gt 0 ] || seeds=(0 1 2 42 111)
bin=./build/lang2ltl
mkdir -p "$out"
printf '| split | commands | read whole %% | clause by clause %% | readings changed | changed and right |\n|---|---:|---:|---:|---:|---:|\n' > "$out/summary.md"
for s in "${seeds[@]}"; do
  split="utt_0.2_$s"
  $bin data split "$split" --punctuated --tsv -o "$out/$split.tsv" 2>/dev/null
  tail -n +2 "$out/$split.tsv" | cut -f3 > "$out/$split.commands"
  tail -n +2 "$out/$split.tsv" | cut -f4 > "$out/$split.gold"
  for mode in whole clauses; do
    margin=()
    [ "$mode" = whole ] && margin=(--clause-margin 0)
    $bin translate --lifted --split "$split" "${margin[@]}" --batch "$out/$split.commands" > "$out/$split.$mode.ltl"
    paste "$out/$split.$mode.ltl" "$out/$split.gold" | $bin equiv --lbt --batch - > "$out/$split.$mode.right"
  done
  n=$(wc -l < "$out/$split.gold")
  w=$(grep -c '^1' "$out/$split.whole.right" || true)
  c=$(grep -c '^1' "$out/$split.clauses.right" || true)
  changed=$(paste "$out/$split.whole.ltl" "$out/$split.clauses.ltl" | awk -F'\t' '$1 != $2' | wc -l)
  fixed=$(paste "$out/$split.whole.ltl" "$out/$split.clauses.ltl" "$out/$split.clauses.right" |
          awk -F'\t' '$1 != $2 && $3 == 1' | wc -l)
  awk -v s="$split" -v n="$n" -v w="$w" -v c="$c" -v ch="$changed" -v f="$fixed" \
    'BEGIN { printf "| %s | %d | %.2f | %.2f | %d | %d |\n", s, n, 100 * w / n, 100 * c / n, ch, f }' >> "$out/summary.md"
done
cat "$out/summary.md"
