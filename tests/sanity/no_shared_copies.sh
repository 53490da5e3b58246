#!/usr/bin/env bash
# Data from ../shared is read from there, never committed into the project.
set -euo pipefail
cd "$1"
if git rev-parse --git-dir >/dev/null 2>&1; then
  hits=$(git ls-files | grep -E 'symbolic_batch12|\.test\.tsv\.gz$|osm_landmarks/|lang2ltl-corl2023' || true)
  if [ -n "$hits" ]; then echo "copies of shared data are tracked:"; echo "$hits"; exit 1; fi
fi
echo "ok: no shared data tracked"
