#!/usr/bin/env python3
"""Whether two CSV tables hold the same results: the same header and rows, each text field
equal and each number equal to within one unit of the last digit it is printed to, or 1e-4 of
the largest number in its column (a fit's estimate near zero moves by its column's rounding,
not its own). glibc picks its exp, log, sin, pow by the CPU (an FMA variant where there is one),
and a rendered frame's last bit can move a calibration's last printed digit on another CPU.
    scripts/csv-close.py committed.csv generated.csv    (exit 0: close; 1: not, and says where)
"""
import csv
import re
import sys

NUMBER = re.compile(r"^[-+]?(\d+)(\.(\d*))?([eE]([-+]?\d+))?$")


def last_digit(text):
    """One unit of the last printed digit of a number's text."""
    m = NUMBER.match(text)
    decimals = len(m.group(3) or "")
    exponent = int(m.group(5) or 0)
    return 10.0 ** (exponent - decimals)


def close(a, b, scale):
    if a == b:
        return True
    if not (NUMBER.match(a) and NUMBER.match(b)):
        return False
    x, y = float(a), float(b)
    unit = max(last_digit(a), last_digit(b))
    return abs(x - y) <= max(1.01 * unit, 1e-4 * max(abs(x), abs(y), scale))


def column_scales(rows):
    """The largest magnitude of each column's numbers."""
    scales = {}
    for r in rows[1:]:
        for j, v in enumerate(r):
            if NUMBER.match(v):
                scales[j] = max(scales.get(j, 0.0), abs(float(v)))
    return scales


def main(committed, generated):
    with open(committed, newline="") as f:
        a = list(csv.reader(f))
    with open(generated, newline="") as f:
        b = list(csv.reader(f))
    if len(a) != len(b):
        print("%s: %d rows, generated %d" % (committed, len(a), len(b)))
        return 1
    scales = column_scales(a)
    for i, (ra, rb) in enumerate(zip(a, b), start=1):
        if len(ra) != len(rb):
            print("%s:%d: %d fields, generated %d" % (committed, i, len(ra), len(rb)))
            return 1
        for j, (x, y) in enumerate(zip(ra, rb)):
            if not close(x, y, scales.get(j, 0.0)):
                column = a[0][j] if a and j < len(a[0]) else str(j + 1)
                print("%s:%d: %s is %s, generated %s" % (committed, i, column, x, y))
                return 1
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1], sys.argv[2]))
