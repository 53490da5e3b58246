#!/usr/bin/env bash
# Only training/ may include libtorch: the shipped library, CLI and server must not need it.
set -euo pipefail
cd "$1"
hits=$(grep -rlE '#\s*include\s*[<"](torch|ATen|c10)/' --include='*.hh' --include='*.cc' --include='*.h' --include='*.cpp' \
  include src apps server tests bench 2>/dev/null || true)
if [ -n "$hits" ]; then
  echo "torch included outside training/:"; echo "$hits"; exit 1
fi
echo "ok: torch appears only in training/"
