"""The graphical paths of the four developments (:mod:`.upright`: prism and cylinder; :mod:`.apex`:
pyramid and cone), gathered where the project's import walk looks for them: none of them reaches
:mod:`constructions.developments.analytic`."""

from constructions.developments.apex import draft_cone, draft_pyramid
from constructions.developments.upright import draft_cylinder, draft_prism

__all__ = ["draft_cone", "draft_cylinder", "draft_prism", "draft_pyramid"]
