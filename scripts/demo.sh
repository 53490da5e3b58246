#!/usr/bin/env bash
# The main job on a bundled example: sets up, builds, then runs lang2ltl end to end on the
# project's own example map (examples/lab.json): English commands through the whole pipeline
# (places found, grounded to the map's landmarks, translated, read back, planned), a place
# the pipeline refuses to guess, then the formula tools and a proven impossibility.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
bash scripts/build.sh
run() { echo; echo "\$ lang2ltl $(printf "%q " "$@")"; ./build/lang2ltl "$@" || true; }
run translate --map examples/lab.json "visit the coffee machine and the printer, but avoid the red chair"
run plan --map examples/lab.json "visit the coffee machine and the printer, but avoid the red chair"
run plan --map examples/lab.json "keep visiting the charging dock and the printer" --json
run translate "go to the bank, then the grocery store twice, and always avoid First Street"
run translate --map examples/lab.json "go to the chair"
run patterns --lbt --max-n 2
run automaton 'G(a -> F b) & F c' --stats --json
run equiv 'G(a -> F b)' '& G i a F b G ! a'
run translate --lifted "go to a then b but never c"
run translate --lifted "visit a at least six times but never go to b"
run plan --map examples/lab.json --ltl 'F workbench & F coffee_machine & G !server_room'
run plan --map examples/lab.json --ltl 'G F charging_dock & G F printer' --json
run plan --map examples/lab.json --ltl 'F (printer & stairs)'
