#!/usr/bin/env bash
# Remakes docs/figures/: each of the report's nine figures drawn from its
# deck (figNN.svg), and the waves measured at the figure's timesteps
# (figNN.txt), which docs/reproduction.md quotes. The tests check that
# these files are what the current build makes; they never run this.
#
#   docs/figures/regenerate.sh [SOLWAVE]   (default build/default/solwave)
set -euo pipefail
cd "$(dirname "$0")/../.."
solwave=${1:-build/default/solwave}
for n in 1 2 3 4 5 6 7 8 9; do
  name=$(printf 'fig%02d' "$n")
  "$solwave" plot --figure "$n" -o "docs/figures/$name.svg" "decks/$name.deck"
  "$solwave" analyze --figure "$n" -o "docs/figures/$name.txt" "decks/$name.deck"
done
