#!/usr/bin/python3
"""Regenerates tests/data/npy/: small .npy files written by numpy itself, so the C++ reader is
tested against the real writer (other byte orders, format versions 2 and 3) without CI needing
Python. Every array holds value[i] = i * 0.25 - 1 (exact in float32), i in C order.
Run: /usr/bin/python3 tests/data/make_npy_fixtures.py (committed files: numpy 1.24.2; numpy >= 1.24
pads headers with spaces for growth, which NpyTest checks writeNpy reproduces byte for byte)."""
import os

import numpy as np
from numpy.lib import format as npformat

HERE = os.path.join(os.path.dirname(os.path.abspath(__file__)), "npy")


def ramp(shape, dtype):
    n = int(np.prod(shape))
    return (np.arange(n, dtype=np.float64) * 0.25 - 1.0).reshape(shape).astype(dtype)


def save(name, array, version=None):
    with open(os.path.join(HERE, name), "wb") as f:
        npformat.write_array(f, array, version=version)


def main():
    os.makedirs(HERE, exist_ok=True)
    save("le_f4_2x6.npy", ramp((2, 6), "<f4"))               # byte-for-byte reference for writeNpy
    save("be_f8_3x6.npy", ramp((3, 6), ">f8"))               # big-endian float64, (T, 3N)
    save("be_f4_2x2x3.npy", ramp((2, 2, 3), ">f4"))          # big-endian float32, (T, N, 3)
    save("le_f8_2x4x3_v2.npy", ramp((2, 4, 3), "<f8"), (2, 0))  # format 2.0
    save("le_f4_3x3_v3.npy", ramp((3, 3), "<f4"), (3, 0))    # format 3.0 (UTF-8 header)
    save("fortran_f4_3x6.npy", np.asfortranarray(ramp((3, 6), "<f4")))
    save("int32_2x3.npy", np.arange(6, dtype="<i4").reshape(2, 3))


if __name__ == "__main__":
    main()
