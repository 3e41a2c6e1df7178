"""A rendered picture as the bytes of the file asked for, chosen by the file's ending.

PNG (and PPM) raysolve writes itself; JPEG, WebP, BMP, TIFF and GIF go through Pillow, which
comes with matplotlib (``pip install 'raysolve[plot]'``). Any other ending, or one that needs
Pillow where it is not installed, is refused before the picture is drawn, so a ``.jpg`` file
never holds PNG bytes.
"""

from __future__ import annotations

import io
from pathlib import Path

import numpy as np

from ..errors import RaysolveError
from ..words import message

#: endings raysolve writes itself, and those Pillow writes, with Pillow's name for each
OWN = {".png": "PNG", ".ppm": "PPM"}
PILLOW = {
    ".jpg": "JPEG",
    ".jpeg": "JPEG",
    ".webp": "WEBP",
    ".bmp": "BMP",
    ".tif": "TIFF",
    ".tiff": "TIFF",
    ".gif": "GIF",
}


def image_format(path: str | Path) -> str:
    """The format ``path``'s ending asks for (PNG, PPM, JPEG …), or a one-line refusal."""
    ending = Path(path).suffix.lower()
    if ending in OWN:
        return OWN[ending]
    if ending not in PILLOW:
        endings = ", ".join([*OWN, *PILLOW])
        raise RaysolveError(message("image-unknown-ending", endings=endings, file=Path(path).name))
    try:
        import PIL.Image  # noqa: F401  (only for these endings)
    except ImportError:
        raise RaysolveError(message("image-needs-pillow", file=path, ending=ending)) from None
    return PILLOW[ending]


def image_bytes(rgb: np.ndarray, kind: str) -> bytes:
    """An (h, w, 3) uint8 picture as the bytes of a ``kind`` file (from :func:`image_format`)."""
    if kind == "PNG":
        from ..scene.png import to_bytes

        return to_bytes(rgb)
    h, w, _ = rgb.shape
    if kind == "PPM":
        return f"P6\n{w} {h}\n255\n".encode("ascii") + np.ascontiguousarray(rgb).tobytes()
    from PIL import Image

    buf = io.BytesIO()
    Image.fromarray(np.ascontiguousarray(rgb), "RGB").save(buf, format=kind)
    return buf.getvalue()
