"""Photographs rectified onto the map (``monge rectify abdel-messih --image``): reading the photo
through Pillow, the output grid in ground metres, bilinear resampling (numpy, no per-pixel
Python), the map PNG transparent outside the footprint and its world file.

Pillow is a runtime dependency for this alone: it reads PNG, JPEG and TIFF (with their many
variants) and writes the map PNG; decoding those formats by hand would be thousands of lines.
"""

from __future__ import annotations

import io
import math
from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np
import numpy.typing as npt

from constructions.abdel_messih import rectify as rc
from drafting.core.errors import UserError
from drafting.core.record import record

if TYPE_CHECKING:
    from collections.abc import Callable

Array = npt.NDArray[np.float64]
#: the largest map raster (pixels) a run writes: beyond it, ask for a coarser --gsd
MAX_PIXELS = 40_000_000
#: the largest photo (pixels) read: a 23 cm film scanned at 12.5 µm is 340 Mpx; refuse beyond
MAX_PHOTO_PIXELS = 400_000_000


@record
class Photo:
    """A photograph as an RGBA array (rows top down), its pixel size (mm) and the principal
    point's offset from the image centre (mm, x′ right, y′ up)."""

    rgba: npt.NDArray[np.uint8]
    pixel_mm: float
    pp_mm: tuple[float, float] = (0.0, 0.0)

    @property
    def width(self) -> int:
        return int(self.rgba.shape[1])

    @property
    def height(self) -> int:
        return int(self.rgba.shape[0])

    def to_pixels(self, x_cm: Array, y_cm: Array) -> tuple[Array, Array]:
        """Image cm about H′ → (column, row) in pixel units, pixel centres at integers."""
        p = self.pixel_mm
        col = (x_cm * 10.0 + self.pp_mm[0]) / p + self.width / 2 - 0.5
        row = self.height / 2 - (y_cm * 10.0 + self.pp_mm[1]) / p - 0.5
        return col, row

    def to_image(self, col: Array, row: Array) -> tuple[Array, Array]:
        """(column, row) → image cm about H′ (the inverse of :meth:`to_pixels`)."""
        p = self.pixel_mm
        x = ((col + 0.5 - self.width / 2) * p - self.pp_mm[0]) / 10.0
        y = ((self.height / 2 - row - 0.5) * p - self.pp_mm[1]) / 10.0
        return x, y


def read_photo(path: str, pixel_mm: float | None, pp_mm: tuple[float, float] = (0.0, 0.0)) -> Photo:
    """The photo at ``path`` as RGBA through Pillow; a UserError for an unreadable file or
    a missing pixel size (checked first: nothing is read for nothing)."""
    if pixel_mm is None:
        raise UserError(
            f"--image {path}: the photo's pixel size is not given; add --pixel-mm MM (e.g. 0.025) "
            "or --dpi DPI (the scan's resolution)"
        )
    from PIL import Image, UnidentifiedImageError

    Image.MAX_IMAGE_PIXELS = MAX_PHOTO_PIXELS
    try:
        with Image.open(path) as im:
            im.load()
            rgba = np.asarray(im.convert("RGBA"), dtype=np.uint8)
    except FileNotFoundError:
        raise UserError(f"--image {path}: no such file") from None
    except IsADirectoryError:
        raise UserError(f"--image {path}: is a folder; give a PNG, JPEG or TIFF file") from None
    except UnidentifiedImageError:
        raise UserError(f"--image {path}: not an image Pillow can read (PNG, JPEG or TIFF)") from None
    except Image.DecompressionBombError:
        raise UserError(f"--image {path}: more than {MAX_PHOTO_PIXELS:,} pixels; scale it down") from None
    except (OSError, SyntaxError, ValueError) as exc:
        raise UserError(f"--image {path}: cannot be read ({' '.join(str(exc).split())})") from None
    return Photo(rgba, pixel_mm, pp_mm)


def bilinear(
    rgba: npt.NDArray[np.uint8], col: Array, row: Array
) -> tuple[npt.NDArray[np.uint8], npt.NDArray[np.bool_]]:
    """Bilinear samples of ``rgba`` at (col, row) (pixel centres at integers), and where they
    fall inside the photo (elsewhere the sample is 0). Shapes follow ``col``."""
    h, w = rgba.shape[:2]
    inside = (col >= -0.5) & (col <= w - 0.5) & (row >= -0.5) & (row <= h - 0.5)
    c = np.clip(np.where(inside, col, 0.0), 0.0, w - 1.0)
    r = np.clip(np.where(inside, row, 0.0), 0.0, h - 1.0)
    c0 = np.minimum(c.astype(np.intp), w - 2) if w > 1 else np.zeros(c.shape, np.intp)
    r0 = np.minimum(r.astype(np.intp), h - 2) if h > 1 else np.zeros(r.shape, np.intp)
    fc = (c - c0)[..., None].astype(np.float32)
    fr = (r - r0)[..., None].astype(np.float32)
    c1 = np.minimum(c0 + 1, w - 1)
    r1 = np.minimum(r0 + 1, h - 1)
    flat = rgba.reshape(-1, rgba.shape[2])
    a = flat[r0 * w + c0].astype(np.float32)
    b = flat[r0 * w + c1].astype(np.float32)
    top = a + (b - a) * fc
    a = flat[r1 * w + c0].astype(np.float32)
    b = flat[r1 * w + c1].astype(np.float32)
    bottom = a + (b - a) * fc
    out = top + (bottom - top) * fr
    out = np.where(inside[..., None], out, 0.0)
    return np.rint(out).astype(np.uint8), inside


def _coarser(g: float) -> float:
    """The next round GSD above ``g`` (1, 2, 2.5, 5 × 10ᵏ)."""
    k = 10.0 ** math.floor(math.log10(g) + 1e-12)
    return next(m * k for m in (1.0, 2.0, 2.5, 5.0, 10.0) if m * k > g * (1 + 1e-9))


def nice_gsd(g: float) -> float:
    """The largest of 1, 2, 2.5, 5 × 10ᵏ not above ``g`` (m): a round ground sample distance."""
    k = 10.0 ** math.floor(math.log10(g))
    return max(m * k for m in (1.0, 2.0, 2.5, 5.0) if m * k <= g * (1 + 1e-12))


def default_gsd(camera: rc.Camera, pixel_mm: float) -> float:
    """The photo's resolution on the ground at the principal point, across the principal line
    (its finest direction there: |OH| / c per image unit), rounded down (:func:`nice_gsd`)."""
    oh = camera.h / math.cos(math.radians(camera.nu))  # cm
    return nice_gsd(pixel_mm / 10.0 * oh / camera.c / 100.0)


@record
class Grid:
    """The map raster: its upper-left corner (ground m), the sample distance and its size."""

    x0: float
    y1: float
    gsd: float
    cols: int
    rows: int

    def centres(self) -> tuple[Array, Array]:
        """The ground (x, y) m of every pixel centre, shape (rows, cols)."""
        xs = self.x0 + (np.arange(self.cols) + 0.5) * self.gsd
        ys = self.y1 - (np.arange(self.rows) + 0.5) * self.gsd
        gx, gy = np.meshgrid(xs, ys)
        return gx, gy

    def world_file(self) -> str:
        """The ESRI world file: pixel size x, rotations, −pixel size y, the upper-left centre."""
        g = self.gsd
        vals = (g, 0.0, 0.0, -g, self.x0 + g / 2, self.y1 - g / 2)
        return "".join(f"{_num(v)}\n" for v in vals)


def _num(v: float) -> str:
    """A fixed format for the world file: up to 10 decimals, no trailing zeros, no −0."""
    text = f"{v:.10f}".rstrip("0").rstrip(".")
    return "0" if text in ("-0", "") else text


def footprint_grid(
    photo: Photo, to_ground: Callable[[Array, Array], tuple[Array, Array]], gsd: float, fit: bool = False
) -> Grid:
    """The grid covering the ground footprint of every photo pixel ``to_ground`` maps (NaN: none),
    its corner on multiples of ``gsd``; with ``fit`` (a chosen, not a given GSD) coarsened to the
    finest round GSD whose map holds :data:`MAX_PIXELS`, else a UserError beyond them."""
    n = 400
    cols = np.linspace(-0.5, photo.width - 0.5, n)
    rows = np.linspace(-0.5, photo.height - 0.5, n)
    cc, rr = np.meshgrid(cols, rows)
    x, y = photo.to_image(cc.ravel(), rr.ravel())
    gx, gy = to_ground(x, y)
    ok = np.isfinite(gx) & np.isfinite(gy)
    if not np.any(ok):
        raise UserError("no pixel of the photo maps to the ground (is the photo beyond the horizon?)")
    gx, gy = gx[ok] / 100.0, gy[ok] / 100.0
    if fit:
        area = (float(gx.max()) - float(gx.min())) * (float(gy.max()) - float(gy.min()))
        while area / (gsd * gsd) > MAX_PIXELS * 0.98:
            gsd = _coarser(gsd)
    x0 = math.floor(float(gx.min()) / gsd) * gsd
    x1 = math.ceil(float(gx.max()) / gsd) * gsd
    y0 = math.floor(float(gy.min()) / gsd) * gsd
    y1 = math.ceil(float(gy.max()) / gsd) * gsd
    ncols, nrows = round((x1 - x0) / gsd), round((y1 - y0) / gsd)
    if ncols * nrows > MAX_PIXELS:
        need = gsd * math.sqrt(ncols * nrows / MAX_PIXELS)
        raise UserError(
            f"--gsd {gsd:g} m: the map would be {ncols} × {nrows} pixels, more than {MAX_PIXELS:,}; "
            f"use --gsd {nice_gsd(need) * (2 if nice_gsd(need) < need else 1):g} or coarser"
        )
    return Grid(x0, y1, gsd, max(ncols, 1), max(nrows, 1))


def rectify_photo(photo: Photo, camera: rc.Camera, grid: Grid, net: rc.Net | None) -> npt.NDArray[np.uint8]:
    """The map raster (rows, cols, RGBA): each ground pixel centre carried back to the photo —
    exactly (eqs. 1–2 and the distortion, :meth:`.rectify.Camera.to_image`) or, with ``net``,
    through the nets' cells (:meth:`.rectify.Net.to_image`) — and sampled bilinearly; alpha 0
    outside the photo (and outside the nets)."""
    gx, gy = grid.centres()
    gx *= 100.0
    gy *= 100.0
    if net is None:
        x, y = camera.to_image(gx, gy, lookup=True)
        valid = np.isfinite(x)  # in front of the camera and within the distortion table
    else:
        x, y, valid = net.to_image(gx, gy)
    col, row = photo.to_pixels(np.where(valid, x, -1e9), np.where(valid, y, -1e9))
    rgba, _ = bilinear(photo.rgba, col, row)  # 0 outside the photo
    rgba[..., 3] *= valid  # transparent outside the footprint (the photo's, the nets')
    return rgba


def png_bytes(rgba: npt.NDArray[np.uint8]) -> bytes:
    """The raster as PNG bytes (Pillow, no metadata: the same pixels give the same bytes)."""
    from PIL import Image

    buf = io.BytesIO()
    Image.fromarray(rgba, "RGBA").save(buf, format="PNG", optimize=False, compress_level=6)
    return buf.getvalue()


def outputs(out: Path, rgba: npt.NDArray[np.uint8], grid: Grid) -> dict[Path, bytes | str]:
    """``map.png`` and ``map.pgw`` in ``out``."""
    return {out / "map.png": png_bytes(rgba), out / "map.pgw": grid.world_file()}
