"""The constructions, one package each, behind one protocol (:mod:`constructions.protocol`).

Each package exports ``CONSTRUCTIONS`` from its ``__init__``; :mod:`constructions.registry` finds
them (and those of installed distributions and of files). The analytic modules are never
imported by the graphical paths (``tests/test_import_walk.py``).
"""
