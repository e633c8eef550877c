"""The kernel's core: errors, value records, 2D geometry of the sheet, clipping, 3D vectors.

Knows no instrument, no view and no sheet; every other layer of :mod:`drafting` builds on it.
"""
