#!/usr/bin/env bash
# Runs each libFuzzer target of the fuzz preset for SECONDS, from the seeds
# (fuzz/seeds, fuzz/regressions, and decks/ for the deck and card reader
# targets), and prints the executions each ran. A crash leaves its input in
# BUILD/fuzz-artifacts/; keep it under fuzz/regressions/TARGET/ once fixed.
# A libFuzzer process uses one core: as many targets run at once as the
# machine has cores (SOLWAVE_FUZZ_JOBS=N to say otherwise), each still for
# SECONDS of its own, so the work per target is that of one at a time.
#
#   fuzz/run.sh [BUILD [SECONDS [TARGET...]]]   (default build/fuzz 60, all of them)
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
source_dir=$(dirname "$here")
build=${1:-$source_dir/build/fuzz}
seconds=${2:-60}
shift $(( $# < 2 ? $# : 2 ))
targets=("$@")
[ ${#targets[@]} -gt 0 ] || targets=(format edit card_reader deck printout punch_spec card_media)

seeds=$build/fuzz-seeds
mkdir -p "$seeds/deck" "$seeds/card_reader" "$seeds/printout" "$seeds/card_media" "$build/fuzz-artifacts"
# A deck is a seed of the deck target with each options byte of interest
# (dialect, blank mode; the core's double precision, CSV, energy), and of
# the card reader target with each FORMAT, 16 items a READ.
for deck in "$source_dir"/decks/*.deck; do
  name=$(basename "$deck" .deck)
  for options in 0 1 2 4 8 16; do
    { printf "\\$(printf %03o "$options")"; cat "$deck"; } > "$seeds/deck/$name-$options"
  done
  for format in 0 1 2 3; do
    { printf "\\$(printf %03o $((format + 128)))"; cat "$deck"; } > "$seeds/card_reader/$name-$format"
  done
done

# The printout target: the head of a few golden printouts of both dialects,
# and the same rendered for a line printer (a "1" record a form feed,
# column 1 dropped), cut to the target's max_len.
for name in fig01 edges unstable all; do
  for dialect in gfortran f2c; do
    head -c 16000 "$source_dir/golden/$dialect/$name.out" > "$seeds/printout/$name-$dialect"
    head -c 16000 "$source_dir/golden/$dialect/$name.out" |
      sed -e 's/^1$/\f/' -e 's/^ //' > "$seeds/printout/$name-$dialect-asa"
  done
done


# The card media target: Figures 1 and 6 on each medium, in its options
# byte (the medium's index, the keypunch's times 8), made by the solwave
# command of the default build when there is one.
solwave=$source_dir/build/default/solwave
if [ -x "$solwave" ]; then
  for deck in "$source_dir"/decks/fig0[16].deck; do
    name=$(basename "$deck" .deck)
    index=2
    for medium in image ebcdic column-binary simh-cbn simh-bcd; do
      { printf "\\$(printf %03o $((index + 8)))"
        "$solwave" cards convert --keypunch 026-fortran --to "$medium" "$deck"; } \
        > "$seeds/card_media/$name-$medium"
      index=$((index + 1))
    done
  done
fi

declare -A max_len=([format]=600 [edit]=64 [card_reader]=4096 [deck]=4096 [printout]=16000
  [punch_spec]=4096 [card_media]=4096)
# fuzz_target TARGET: runs it, its log to BUILD/fuzz-TARGET.log, and
# writes its line of the summary to BUILD/fuzz-TARGET.result.
fuzz_target() {
  local target=$1 result corpus=$build/fuzz-corpus/$1 log=$build/fuzz-$1.log
  mkdir -p "$corpus"
  local dirs=("$corpus") dict=()
  for dir in "$here/seeds/$target" "$here/regressions/$target" "$seeds/$target"; do
    [ -d "$dir" ] && dirs+=("$dir")
  done
  [ -f "$here/$target.dict" ] && dict=(-dict="$here/$target.dict")
  if "$build/fuzz/${target}_fuzzer" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 \
      -max_len="${max_len[$target]}" -print_final_stats=1 \
      -artifact_prefix="$build/fuzz-artifacts/$target-" "${dict[@]}" "${dirs[@]}" > "$log" 2>&1; then
    result=ok
  else
    result=FAILED
  fi
  local executions
  executions=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log")
  printf '%-12s %s  %s executions in %s s, corpus %s\n' "$target" "$result" \
    "${executions:-?}" "$seconds" "$(ls "$corpus" | wc -l)" > "$build/fuzz-$target.result"
}

jobs=${SOLWAVE_FUZZ_JOBS:-$(nproc)}
for target in "${targets[@]}"; do
  rm -f "$build/fuzz-$target.result"
  while [ "$(jobs -rp | wc -l)" -ge "$jobs" ]; do wait -n || true; done
  fuzz_target "$target" &
done
wait
status=0
for target in "${targets[@]}"; do
  result=$build/fuzz-$target.result
  if [ ! -f "$result" ] || grep -q ' FAILED ' "$result"; then
    status=1
    tail -40 "$build/fuzz-$target.log"
  fi
  cat "$result" 2>/dev/null || echo "$target: no result"
done
exit $status
