"""The drafting tools: the pencil (noise) model, the operation log, steps and line classes, and
the instruments of the :class:`~drafting.tools.instruments.Drafter` (ruler, set square, compass,
divider, protractor, scale). Builds on :mod:`drafting.core` only.
"""
