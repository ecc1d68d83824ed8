#!/usr/bin/env bash
# Regenerates golden/gfortran/NAME.out and golden/f2c/NAME.out for every
# decks/NAME.deck from the reference builds of legacy/solwave.f. Never run
# by the test suite: the golden files are the references it checks against.
# Usage: golden/regenerate.sh   (or: cmake --build --preset default --target golden)
set -euo pipefail
top=$(cd "$(dirname "$0")/.." && pwd)
bin=$(mktemp -d)
trap 'rm -rf "$bin"' EXIT
"$top/legacy/build.sh" "$bin"
for dialect in gfortran f2c; do
  mkdir -p "$top/golden/$dialect"
  rm -f "$top/golden/$dialect"/*.out
  for deck in "$top"/decks/*.deck; do
    name=$(basename "$deck" .deck)
    status=0
    "$bin/solwave-$dialect" < "$deck" > "$top/golden/$dialect/$name.out" 2>/dev/null || status=$?
    if [ "$status" -ne 0 ]; then
      echo "golden/regenerate.sh: $dialect build exited $status on decks/$name.deck" >&2
      exit 1
    fi
  done
done
echo "golden/: $(ls "$top"/decks/*.deck | wc -l) decks x 2 dialects regenerated"
