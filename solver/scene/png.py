"""PNG files with zlib and struct only: 8-bit RGB, written and (our own) read back."""

from __future__ import annotations

import struct
import zlib

import numpy as np

_SIGNATURE = b"\x89PNG\r\n\x1a\n"


def _chunk(kind: bytes, data: bytes) -> bytes:
    return struct.pack(">I", len(data)) + kind + data + struct.pack(">I", zlib.crc32(kind + data))


def to_bytes(rgb: np.ndarray) -> bytes:
    """An (h, w, 3) uint8 array as the bytes of a PNG file (filter 0 on every row)."""
    h, w, _ = rgb.shape
    raw = np.zeros((h, w * 3 + 1), dtype=np.uint8)
    raw[:, 1:] = rgb.reshape(h, w * 3)
    header = struct.pack(">IIBBBBB", w, h, 8, 2, 0, 0, 0)
    return b"".join(
        (
            _SIGNATURE,
            _chunk(b"IHDR", header),
            _chunk(b"IDAT", zlib.compress(raw.tobytes(), 6)),
            _chunk(b"IEND", b""),
        )
    )


def from_bytes(data: bytes) -> np.ndarray:
    """Read back an 8-bit RGB PNG written with filter 0 (as :func:`to_bytes` writes them)."""
    if data[:8] != _SIGNATURE:
        raise ValueError("not a PNG file")
    pos, idat, w, h = 8, b"", 0, 0
    while pos < len(data):
        (length,) = struct.unpack(">I", data[pos : pos + 4])
        kind, body = data[pos + 4 : pos + 8], data[pos + 8 : pos + 8 + length]
        pos += 12 + length
        if kind == b"IHDR":
            w, h, depth, colour = struct.unpack(">IIBB", body[:10])
            if (depth, colour) != (8, 2):
                raise ValueError("only 8-bit RGB PNGs are read here")
        elif kind == b"IDAT":
            idat += body
    raw = np.frombuffer(zlib.decompress(idat), dtype=np.uint8).reshape(h, w * 3 + 1)
    if raw[:, 0].any():
        raise ValueError("only PNGs with filter 0 on every row are read here")
    return raw[:, 1:].reshape(h, w, 3).copy()


def to_rgb8(colour: np.ndarray) -> np.ndarray:
    """Linear colours in [0, 1] (clipped) → 8-bit, rounded to nearest."""
    return np.clip(np.rint(np.clip(colour, 0.0, 1.0) * 255.0), 0, 255).astype(np.uint8)
