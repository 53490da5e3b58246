#!/usr/bin/env bash
# Gives each shipped lifted model file its arity-free pattern classifier (nlp/pattern_classifier.hh,
# docs/training.md, "The arity-free pattern classifier"): for each split, the training corpus of
# the shipped light recipe (a run of 0 epochs writes WORK/corpus.tsv, with the split's held-out
# formulas and types left out of the synthetic data as in every training run), then
# `l2l-train classifier`, which replaces any classifier the file had. About 20 s per file.
# Needs build-train (-DL2L_TRAINING=ON) and .cache/lexicon (scripts/setup-lexicon.sh).
# Usage: scripts/attach-classifiers.sh [WORK_DIR] [SPLIT...]   (default: all 16 files;
#        "-" is the default model, trained on every human row)
set -euo pipefail
cd "$(dirname "$0")/.."
work="${1:-build-train/classifiers}"
shift || true
splits=("$@")
if [ ${#splits[@]} -eq 0 ]; then
  splits=(- utt_0.2_0 utt_0.2_1 utt_0.2_2 utt_0.2_42 utt_0.2_111)
  for f in 0 1 2 3 4; do splits+=("ltl_formula_9_42_fold$f" "ltl_type_3_42_fold$f"); done
fi
train=./build-train/l2l-train
mkdir -p "$work"
for s in "${splits[@]}"; do
  name="$s"; file="models/lifted_$s.l2lw"
  if [ "$s" = - ]; then name=default; file=models/lifted_default.l2lw; fi
  # the corpus only: 0 epochs of a tiny network (its file is thrown away)
  "$train" lifted ../shared/data "$work/$name.tiny.l2lw" "$work/$name" "$s" 0 1 7 \
    synthetic=10000 min_type=120 compositions=1000 vectors=.cache/lexicon/vectors.bin \
    oov_min_cosine=0.6 emb=32 enc_hidden=32 dec_hidden=32 > "$work/$name.corpus.log" 2>&1
  "$train" classifier "$work/$name.l2lw" "$file" "$work/$name/corpus.tsv"
  mv "$work/$name.l2lw" "$file"
done
