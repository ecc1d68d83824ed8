#!/usr/bin/env bash
# Builds the two reference programs from legacy/solwave.f:
#   OUTDIR/solwave-gfortran   gfortran -std=legacy -O2
#   OUTDIR/solwave-f2c        f2c, then cc -O2 against libf2c
#   OUTDIR/solwave-gfortran-bz, OUTDIR/solwave-f2c-bz
#                             the same with OPEN(5,BLANK='ZERO') before the
#                             first READ: the FORTRAN 66 reading of blanks,
#                             for cross-checking --blank zero (feed these
#                             decks padded to 80 columns: neither runtime
#                             counts the blanks it pads a short card with)
# Both without contraction into FMA or fast-math, like the port, so that
# REAL arithmetic is IEEE single precision in the program's order.
# Usage: legacy/build.sh OUTDIR [gfortran|f2c ...]   (default: both)
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
out=${1:?usage: legacy/build.sh OUTDIR [gfortran|f2c]}
shift
which=("$@")
[ ${#which[@]} -gt 0 ] || which=(gfortran f2c)
mkdir -p "$out"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
cp "$here/solwave.f" "$tmp/solwave.f"
sed "/^C     SPECIFY INPUT PARAMETERS/i\\      OPEN(5,BLANK='ZERO')" "$here/solwave.f" > "$tmp/solwavebz.f"
grep -q "BLANK='ZERO'" "$tmp/solwavebz.f"
for w in "${which[@]}"; do
  case $w in
    gfortran|gfortran-bz)
      src=solwave.f; [ "$w" = gfortran ] || src=solwavebz.f
      gfortran -std=legacy -O2 -ffp-contract=off -ffpe-summary=none \
        -o "$out/solwave-$w" "$tmp/$src" ;;
    f2c|f2c-bz)
      src=solwave; [ "$w" = f2c ] || src=solwavebz
      (cd "$tmp" && f2c -w $src.f >/dev/null 2>&1)
      cc -O2 -ffp-contract=off -o "$out/solwave-$w" "$tmp/$src.c" -lf2c -lm ;;
    *) echo "legacy/build.sh: unknown reference '$w'" >&2; exit 2 ;;
  esac
done
