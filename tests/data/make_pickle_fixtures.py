#!/usr/bin/env python3
"""Writes the small pickle fixtures under tests/data/pickle/ that PickleTest.cpp reads.

Run from anywhere:  /usr/bin/python3 tests/data/make_pickle_fixtures.py
Needs only numpy. Output is deterministic; the tests recompute the expected values from the
same formulas (see value()), so regenerate both together if you change them.
"""
import os
import pickle
import struct

import numpy as np

OUT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "pickle")


def value(subject_index, vertex, coord):
    # Exactly representable in float32 and float64.
    return (subject_index + 1) * 10.0 + vertex * 1.5 + coord * 0.25 - 1.0


def template(subject_index, n):
    return np.array([[value(subject_index, i, c) for c in range(3)] for i in range(n)], dtype=np.float64)


TEMPLATES = {"subjA": template(0, 5), "FaceTalk_170728_03272_TA": template(1, 5)}
MASKS = {
    "lips": np.array([3, 1, 2, 1], dtype=np.int64),          # unsorted, with a repeat
    "forehead": np.array([7, 8, 9], dtype=np.int64),
    "eye_region": np.array([9, 10, 4], dtype=np.int32),
    "face": np.arange(0, 12, dtype=np.int64),
}


class Python2Pickler(pickle._Pickler):
    """Emits what Python 2's cPickle wrote at protocol 2: byte strings (keys, dtype codes, raw
    array data) as SHORT_BINSTRING/BINSTRING instead of Python 3's _codecs.encode detour."""

    dispatch = pickle._Pickler.dispatch.copy()

    def save_py2_string(self, obj):
        data = obj.encode("latin1") if isinstance(obj, str) else obj
        if self.proto == 0:  # STRING with a Python 2 repr: 'a\x00\n\\'
            escaped = "".join(
                {"\\": "\\\\", "'": "\\'", "\n": "\\n", "\t": "\\t", "\r": "\\r"}.get(chr(b), chr(b))
                if 32 <= b < 127 or chr(b) in "\n\t\r" else "\\x%02x" % b
                for b in data
            )
            self.write(pickle.STRING + b"'" + escaped.encode("ascii") + b"'\n")
        elif len(data) < 256:
            self.write(pickle.SHORT_BINSTRING + bytes([len(data)]) + data)
        else:
            self.write(pickle.BINSTRING + struct.pack("<i", len(data)) + data)
        self.memoize(obj)

    dispatch[bytes] = save_py2_string
    dispatch[str] = save_py2_string


def py2_dumps(obj, protocol=2):
    import io

    buf = io.BytesIO()
    Python2Pickler(buf, protocol=protocol).dump(obj)
    return buf.getvalue()


def write(name, data):
    with open(os.path.join(OUT, name), "wb") as f:
        f.write(data)


def main():
    os.makedirs(OUT, exist_ok=True)
    write("templates_p2_py2.pkl", py2_dumps(TEMPLATES))
    write("templates_p0_py2.pkl", py2_dumps(TEMPLATES, protocol=0))
    write("templates_p2.pkl", pickle.dumps(TEMPLATES, protocol=2))
    write("templates_p4.pkl", pickle.dumps(TEMPLATES, protocol=4))
    write("templates_p5.pkl", pickle.dumps(TEMPLATES, protocol=5))
    write("templates_p0.pkl", pickle.dumps(TEMPLATES, protocol=0))
    odd = {k: np.asfortranarray(v.astype(">f8")) for k, v in TEMPLATES.items()}
    write("templates_fortran_bigendian.pkl", pickle.dumps(odd, protocol=2))
    write("templates_float32.pkl", pickle.dumps({k: v.astype(np.float32) for k, v in TEMPLATES.items()}, protocol=2))
    write("flame_masks_p2_py2.pkl", py2_dumps(MASKS))
    write("flame_masks_p4.pkl", pickle.dumps(MASKS, protocol=4))

    # Broken or wrong inputs: each must be rejected with a clear message.
    good = pickle.dumps(TEMPLATES, protocol=2)
    write("truncated.pkl", good[: len(good) // 2])
    write("no_stop.pkl", good[:-1])
    write("not_a_dict.pkl", pickle.dumps([TEMPLATES["subjA"]], protocol=2))
    write("wrong_dtype.pkl", pickle.dumps({"subjA": np.arange(15, dtype=np.int64).reshape(5, 3)}, protocol=2))
    write("wrong_shape.pkl", pickle.dumps({"subjA": np.zeros((5, 2))}, protocol=2))
    write("not_arrays.pkl", pickle.dumps({"subjA": "hello"}, protocol=2))
    write("object_array.pkl", pickle.dumps({"subjA": np.array([1, "x"], dtype=object)}, protocol=2))
    write("masked_array.pkl", pickle.dumps({"subjA": np.ma.masked_array(np.zeros((5, 3)))}, protocol=2))
    write("int_keys.pkl", pickle.dumps({1: TEMPLATES["subjA"]}, protocol=2))
    write("empty_dict.pkl", pickle.dumps({}, protocol=2))
    # Hostile lengths and references.
    write("huge_length.pkl", b"\x80\x02}q\x00X\xff\xff\xff\x7fabc")           # BINUNICODE of 2 GiB
    write("huge_bytes8.pkl", b"\x80\x04\x8e" + struct.pack("<Q", 1 << 62) + b"xx")
    write("bad_memo.pkl", b"\x80\x02h\x05.")                                  # BINGET of nothing
    write("stack_underflow.pkl", b"\x80\x02s.")                               # SETITEM on empty stack
    write("unknown_opcode.pkl", b"\x80\x02\xff.")
    write("bad_protocol.pkl", b"\x80\x09}.")
    write("data_size_mismatch.pkl", _size_mismatch())
    write("not_a_pickle.pkl", b"\x93NUMPY\x01\x00 this is an npy file, not a pickle")

    # The Python 2 style files must load the way FaceFormer loads templates.pkl.
    for name in ("templates_p2_py2.pkl", "templates_p0_py2.pkl"):
        with open(os.path.join(OUT, name), "rb") as f:
            loaded = pickle.load(f, encoding="latin1")
        assert all(np.array_equal(loaded[k], v) for k, v in TEMPLATES.items()), name


def _size_mismatch():
    # A (5, 3) float64 array whose data string is 8 bytes short: written by hand (protocol 2).
    arr = TEMPLATES["subjA"]
    raw = arr.tobytes()[:-8]

    class Fake:
        def __reduce__(self):
            return (np.core.multiarray._reconstruct, (np.ndarray, (0,), b"b"),
                    (1, (5, 3), np.dtype("f8"), False, raw))

    return pickle.dumps({"subjA": Fake()}, protocol=2)


if __name__ == "__main__":
    main()
