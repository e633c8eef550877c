"""Moved to :mod:`drafting.tools.steps`; this name stays so that construction files written for it keep working."""

from drafting.tools.steps import *  # noqa: F403
