"""Moved to :mod:`drafting.dg.surfaces`; this name stays so that construction files written for it keep working."""

from drafting.dg.surfaces import *  # noqa: F403
