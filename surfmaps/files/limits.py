"""How many pixels an image may claim before surfmaps refuses to read it.

The limit is checked from a file's header (an image's, a KTX2 level index's) before anything is
allocated or decoded, so a small file that claims gigabytes fails at once.
"""

from __future__ import annotations

import os

from surfmaps.errors import ImageTooLargeError

#: The default pixel limit (width x height) of every image surfmaps reads: 2^28 = 16384^2. A fixed
#: number, not one derived from free memory, so a file that converts on one machine converts on
#: every machine with the same settings; it is checked from the file's header before any pixel is
#: decoded. At the limit a height map is 1 GiB of float32 and its float normal map 3 GiB.
DEFAULT_MAX_PIXELS = 1 << 28


def check_pixel_limit(width: int, height: int, *, max_pixels: int | None = DEFAULT_MAX_PIXELS,
                      path: str | os.PathLike | None = None) -> None:
    """Raise ImageTooLargeError when width x height exceeds max_pixels (None: no limit).

    The message names the file, its size and the limit. Callers check a header with this before
    allocating or decoding anything.
    """
    if max_pixels is not None and int(width) * int(height) > int(max_pixels):
        raise ImageTooLargeError(
            f"{width}x{height} = {int(width) * int(height)} pixels is over the limit of "
            f"{int(max_pixels)} pixels (raise the pixel limit to read it)", path=path)
