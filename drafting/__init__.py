"""Monge: descriptive-geometry drafting on a 2D sheet.

The kernel (geometry, instruments, Monge views, surfaces, steps) knows no paper and no output
format; renderers live in :mod:`drafting.render` and are the only users of svgwrite and cairosvg.
"""

__version__ = "0.1.0"
