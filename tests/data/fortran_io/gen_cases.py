#!/usr/bin/env python3
"""Writes the probe inputs for make_tables.sh: which values and fields to
ask gfortran and f2c about. The answers come from the compilers, never
from here. Seeded, so a rerun asks the same questions."""
import decimal
import itertools
import random
import struct
import sys

rng = random.Random(1972)
decimal.getcontext().prec = 120


def fbits(x):
    """The bits of x rounded to single precision, as a signed int."""
    return struct.unpack('<i', struct.pack('<f', x))[0]


def from_bits(u):
    return struct.unpack('<i', struct.pack('<I', u & 0xffffffff))[0]


SPECIAL = [from_bits(0x7fc00000), from_bits(0xffc00000),
           from_bits(0x7f800001), from_bits(0x7f800000),
           from_bits(0xff800000), from_bits(0x80000000), 0,
           from_bits(0x00000001), from_bits(0x7f7fffff)]
EDGE_VALUES = [0.4, -0.4, 0.5, -0.5, 1.5, 2.5, -2.5, 0.04, 0.05, -0.05,
               0.1, -0.1, 1e-7, -1e-7, 9.5, -9.5, 0.96, -0.96, 0.999,
               -0.999, 1.0, -1.0, 9.99, 99.5, -99.5, 123.456, -123.456,
               0.000005, 1e6, -1e6, 1e10, 1e30, 0.015625, 0.046875,
               999.9995, 12345.678, -0.0049, 0.0051]
PROGRAM_EDITS = [(10, 5), (5, 0), (5, 3), (7, 5), (4, 1), (6, 3), (4, 2)]


def output_cases():
    rows = []
    for w in range(1, 13):
        for d in sorted({0, 1, 2, 3, 5, w - 1}):
            if d < 0 or d >= max(w, 1) and d != 0:
                continue
            for b in SPECIAL:
                rows.append((w, d, b))
            for v in EDGE_VALUES:
                rows.append((w, d, fbits(v)))
    for w, d in PROGRAM_EDITS:
        for _ in range(300):  # log-uniform magnitudes, both signs
            v = 10.0 ** rng.uniform(-8, w) * rng.choice((1, -1))
            rows.append((w, d, fbits(v)))
        for _ in range(150):  # the floats nearest a decimal midpoint
            n = rng.randrange(0, 10 ** min(w - 1, 7))
            b = fbits((n + 0.5) / 10 ** d) + rng.choice((-1, 0, 1))
            rows.append((w, d, b * rng.choice((1, -1)) if b else 0))
        for _ in range(100):  # exact ties: odd / 2**(d+1) has d+1 decimals
            odd = 2 * rng.randrange(0, 10 ** min(w - 2, 6)) + 1
            v = odd / 2 ** (d + 1) * rng.choice((1, -1))
            if abs(v) < 2 ** 24:
                rows.append((w, d, fbits(v)))
    ints = [0, 1, -1, 9, -9, 10, -10, 99, -99, 100, 12, 123456, -1234,
            99999, -9999, 2147483647, -2147483648, 1000000000]
    ints += [rng.randrange(-10 ** 9, 10 ** 9) for _ in range(20)]
    for w in range(1, 13):
        for i in ints:
            rows.append((w, -1, i))
    return [f'{w} {d} {b}' for w, d, b in rows]


def field_lines(mode, kind, w, d, fields):
    return [f'{mode}{kind}{w:2d}{d:2d}|{f}' for f in fields]


HAND_F = ['     12345', '       1.5', '       1e2', '       1E2',
          '       1d2', '       1D2', '       1q2', '     1.5+3', '    1.5-3 ',
          '         -', '         +', '          ', '  1 2 3 4 ', '       inf',
          '       nan', '  Infinity', '       NaN', ' -Infinity', '      +inf',
          '      -nan', '     nan()', '  nan(123)', '  nan(abc)', '    i n f ',
          '     infin', 'infinity  ', '  inf   x ', '   - inf  ', '   inf 1  ',
          '  nan() x ', '  nan()x  ', '  nan(()) ', '     nan( ', '    nan)  ',
          'infinity1 ', '  inf.    ', '     inf  ', '     1.2.3', '      1.5e',
          '     1.5e+', '        1X', '       1-2', '      1--2', '       .  ',
          '       -. ', '       e5 ', '      1e 5', '      1.5 ', '       12-',
          '       +-1', '     - 1.5', '      9e99', '   1.e+100', '     1e-50',
          '     1e-40', '   1.0e-40', '    1.5E+3', '    1.5D-3', '     1.5 3',
          '     1.5 e', '     e+   ', '     .e5  ', '     -e5  ', '    .5e1.2',
          '  ,       ', '   --     ', '   +.     ', '1.5e-3    ', '1.5e-39   ',
          '1.5e-45   ', '   1.5e1-2', '    1.5ee3', '       1e9', '        -0',
          '    0.0e-5', '1234567891', '123456789.', '     1e+ 5', '     1e +5',
          '     1e5 5', '     1e-5 ', '    1e - 5', '    1.5+ 5', '    1.5 +5',
          '     -  .5', '     +e   ', '     +e1  ', '   1.5e+  ', '   1.5e-  ',
          '  1.5e9999', '  1.5e9995', '1e99999999', '      1.5q', ' 1.5 E 0 3',
          '      1.5E', '     .1e-0', '   00000.1', '0000000001', '.000000001',
          '    60.   ', '  -60.    ', '       1.5', '     -1.25', '      .01 ',
          '      e 1 ', '  1.5e-3.0', '     1.5e3', '  1 . 5   ', ' 1 . 5 e 3',
          '     1/2  ', '    $1.5  ', '  +.5e+1  ', '  -.5e-1  ']
HAND_F5 = ['  60.', '   60', '  -.5', '   1+', '  1e+', '   .5', '  0.5',
           '  1.5', '  2.5', '     ', '   -0', '  -0.', '  1 5', '15   ',
           ' 1.  ', '12345', '99999', '1e+10', '1e-10', '1.5e1', '    -',
           '  100', '  10.', ' 20. ', '  -10']
HAND_I = ['    -', '    +', '1    ', ' 1 2 ', '     ', '  1X ', ' 1.0 ',
          '  1e2', '- 1  ', '1 - ', '  +12', '+ 12 ', '  12-', '  1,2',
          '  -0 ', '-    ', '+    ', '- -  ', '99999', '-9999', '  101',
          '    1', '  400', '00001', '   .  ', '  inf', ' 1 -1', '  --1']
HAND_I12 = ['  2147483647', '  2147483648', ' -2147483648', ' -2147483649',
            '+2147483647 ', '0002147483648', '000000000001', '99999999999',
            '-0000000000 ', ' 2 147483647', '-2 147483648']


def input_cases():
    lines = []
    for mode in 'NZ':
        lines += field_lines(mode, 'F', 10, 5, HAND_F)
        lines += field_lines(mode, 'F', 5, 0, HAND_F5)
        lines += field_lines(mode, 'I', 5, 0, HAND_I)
        lines += field_lines(mode, 'I', 12, 0, HAND_I12)
    # Every field of four characters over a small alphabet: the grammar.
    for mode in 'NZ':
        lines += field_lines(mode, 'F', 4, 1, (''.join(t) for t in
                             itertools.product(' 01.e+-', repeat=4)))
        lines += field_lines(mode, 'I', 4, 0, (''.join(t) for t in
                             itertools.product(' 10-+.', repeat=4)))
    # Random numbers as they might be punched, for correct rounding.
    rand_f = []
    for _ in range(400):
        v = 10.0 ** rng.uniform(-6, 6) * rng.choice((1, -1))
        style = rng.randrange(4)
        if style == 0:
            s = f'{v:.{rng.randrange(0, 8)}f}'
        elif style == 1:
            s = f'{v:.{rng.randrange(0, 5)}e}'
        elif style == 2:
            s = str(rng.randrange(0, 10 ** rng.randrange(1, 11)))
        else:
            s = f'{v:.{rng.randrange(1, 7)}g}'
        if len(s) <= 10:
            rand_f.append(s.rjust(10) if rng.randrange(2) else s.ljust(10))
    lines += field_lines('N', 'F', 10, 5, rand_f)
    # Decimals very near the midpoint between two floats, in wide fields:
    # correct rounding straight to single precision is not rounding
    # through double.
    hard = []
    for _ in range(60):
        u = rng.randrange(0x00800000, 0x7f000000)
        lo = struct.unpack('<f', struct.pack('<I', u))[0]
        hi = struct.unpack('<f', struct.pack('<I', u + 1))[0]
        mid = decimal.Decimal((lo + hi) / 2)  # exact in double and here
        for factor in ('1.00000000000000000001', '0.99999999999999999999'):
            t = format(mid * decimal.Decimal(factor), '.30e')
            hard.append(t.rjust(40))
    lines += field_lines('N', 'F', 40, 0, hard)
    return lines


if __name__ == '__main__':
    which = sys.argv[1]
    out = output_cases() if which == 'output' else input_cases()
    sys.stdout.write('\n'.join(out) + '\n')
