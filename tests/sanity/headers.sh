#!/usr/bin/env bash
# Every public header starts with an SPDX line, has #pragma once, and says what it is for in a
# /// comment within its first lines (docs/design.md, "Headers").
set -euo pipefail
cd "$1"
bad=0
while IFS= read -r h; do
  head -1 "$h" | grep -q 'SPDX-License-Identifier' || { echo "$h: no SPDX line"; bad=1; }
  grep -q '^#pragma once' "$h" || { echo "$h: no #pragma once"; bad=1; }
  head -8 "$h" | grep -q '^///' || { echo "$h: no /// summary in its first lines"; bad=1; }
done < <(find include -name '*.hh' | sort)
[ $bad -eq 0 ] && echo "ok: $(find include -name '*.hh' | wc -l) headers"
exit $bad
