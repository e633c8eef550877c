"""Plates of Abdel-Messih's projective nets: the axis construction and the two nets.

The plates lay out (sheet, scale, tables, notes, placing); the construction drafts: the axes
steps i)–v) in :mod:`constructions.abdel_messih.construction`, the nets in
:mod:`constructions.abdel_messih.nets`. One module per plate — :mod:`.axes`, :mod:`.image_net`,
:mod:`.map_net` (its distortion plot in :mod:`.plot`) — and :mod:`.shared` for what they share.

- ``abdel-messih-axes``: steps i)–v) of §III for one circle k′ (the middle one of ``radii``; pass
  ``--param radii=R`` for another), and one ray of the given pencil (the one nearest 45°) with
  its corresponding ray, drafted in the side view, the revolved picture plane and the map; a
  table of the results read on the sheet beside the analytic ones. Step series with ``--steps``.
- ``abdel-messih-image-net``: the image at 1:1 — the 23 × 23 cm photograph frame, H′, the circles
  r′ of ``radii`` and the rays through H′ (by default θ′ every 10°, given). With
  ``--param overlay=true`` the same net for printing on film (see :func:`.image_net.build_image_net`).
- ``abdel-messih-map-net``: the map at the scale the paper derives, 1 : h/(n·c): N, H, the map
  rays through H (by default drafted from the image rays, θ read), the ellipses (each placed
  from the axes drafted for it), the footprint of the photograph frame; with ``distortion=`` the
  uncorrected ellipses dashed, the corrected ones solid and a plot of Δr′(r′).

Rays: ``rays`` and ``image_rays``
---------------------------------
The paper chooses the net in the image: "a net of rays through H′ and concentric circles about
H′". So the three plates are driven by ``image_rays`` (θ′ at H′ from y′, default 0°, 10°, …,
350°): the image rays are the given, regular pencil, and each map ray through H is drafted from
its image ray through the side view and read with the protractor
(:func:`constructions.abdel_messih.construction.ray_map`). The solver's ``rays`` (map angles θ,
the input of ``monge solve`` and of the check's map → image part) drives them instead when it is
set to anything but its default: then the map rays are given and the image rays drafted
(:func:`~constructions.abdel_messih.construction.ray_image`). Setting both is an error (see
:func:`~constructions.abdel_messih.construction.ray_pencil`). Either way the image net is
labelled with θ′ and the map net with θ — the given angle as given, the drafted one as read to
0.1° — and the rays tables list the given angle beside the one read; the notes say which pencil
is given.

Units and scales (one convention for the three plates)
------------------------------------------------------
The paper's model unit is the cm (image cm at 1:1, map cm at the map scale); the sheet is in mm.
A plate's :class:`~drafting.sheet.Scale` counts **model cm per sheet mm**: "1:1" is
``Scale(0.1, "1:1")`` — 1 cm of the model is 10 mm on the sheet — and the scale bar is in cm, so
its ``data-model-length / data-length-mm`` is 0.1 × the ratio of ``data-scale`` (cm against
mm; plate-lint accepts that factor). ``--scale 1:2`` draws 1 cm as 5 mm. The construction frames
(:class:`~drafting.dg.monge.MongeFrame`) keep the project's convention of model *mm* per sheet mm,
which is what :func:`drafting.sheet.layout.place_monge` and :func:`drafting.sheet.choose_scale` expect.

The map net is a map: its ``data-scale`` is the terrain scale 1 : N·k, where N = h/(n·c) is the
paper's map scale (10,000 for the defaults) and k the sheet scale of the map cm (k = 1: one map
cm is 10 mm, as the paper's second set of equations means it); ``--scale`` there names the
terrain scale (``--scale 1:20000`` draws the default map at k = 2). Its scale bar is in terrain
metres (``data-model-length / data-length-mm`` = 0.001 × the ratio: m against mm).
"""

from __future__ import annotations

from plates.abdel_messih.axes import build_axes
from plates.abdel_messih.image_net import build_image_net, build_image_net_overlay
from plates.abdel_messih.map_net import build_map_net
from plates.abdel_messih.shared import SPECS

__all__ = ["SPECS", "build_axes", "build_image_net", "build_image_net_overlay", "build_map_net"]
