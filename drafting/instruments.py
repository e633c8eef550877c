"""Moved to :mod:`drafting.tools.instruments`; this name stays so that construction files written for it keep working."""

from drafting.tools.instruments import *  # noqa: F403
