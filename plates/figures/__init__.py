"""Figures: the seed papers' space figures as pictorial drawings, from the constructions' data.

The builders live in :mod:`plates.figures.hashish_shebl` and :mod:`plates.figures.abdel_messih`,
the assembly of a figure's plate (no paper's geometry) in :mod:`plates.figures.common`; this
package exports them all, as the catalogue names them (``plates.figures:build_hs_fig1`` …).

Each builder takes the parameters of a construction (``monge solve NAME``; defaults are the
papers' examples), computes the 3D configuration from the analytic modules (these figures are
illustrations, not constructions) and draws it with :mod:`drafting.pictorial`, hidden lines
dashed. Without ``--sheet`` a builder returns a figure (:class:`~drafting.sheet.plate.Figure`: no
title block, cropped, ``--width`` for a book's column); with a sheet, a plate with the figure
fitted to its drawing area, a title block and a note naming the projection.

- ``hashish-shebl-fig1`` (``hashish-shebl-transform``): the frame of reference of §2.1 — O on the
  Z axis, the camera axis OA meeting the terrain plane π in N_a, the horizontal plane π₁ through
  N_a meeting the Z axis in L, the X and Y axes, the image plane ρ with A and B; ν and φ.
- ``hashish-shebl-fig2`` (``hashish-shebl-transform``): π's trace triangle MVT with γ = ∠TVM,
  N_a on MV and the right triangle T L N_a of eq. (5).
- ``hashish-shebl-fig3`` (``hashish-shebl``): the image plane ρ in true shape with the ordinary
  axes x, y (through the fiducial marks), the axes x₁, y₁ (y₁ towards B), A, B, P₁, r and θ.
- ``hashish-shebl-fig4`` (``hashish-shebl``): the analytical solution (§3.1) — the cylinder ε of
  radius r about OA, the line OP produced beyond O to P₁ on ε, the right triangle O A P₁ with
  c = OA and r = AP₁.
- ``abdel-messih-fig1`` (``abdel-messih``): an oblique image over a horizontal terrain π₁ (§II) —
  O, N, H, H′, h = NO, c = OH′, ν, the axes x, y, z and x′, y′, a ground point P with its image P′.
- ``abdel-messih-fig2`` (``abdel-messih``): the circle k′ about H′ and the ellipse k of §III with
  A₁, A₂, M, B and their images A₁′, A₂′, M′, B′, the rays from O and the cone's outline.

Choices (documented here because the papers leave them to the figure):

- **The terrain plane of Figs. 1–2.** The transform solver's default terrain is horizontal
  (a = b = 0), on which π and π₁ coincide and π has no trace triangle. When *both* a and b have
  their solver defaults 0 these figures draw π with ``a = b = 0.5`` (:data:`TERRAIN_AB`): the paper's
  case a, b, k > 0 of eq. (2), T below L. Any other a, b are drawn as given (Fig. 2 needs a ≠ 0,
  b ≠ 0).
- **Views.** Fig. 1: a trimetric from above π and π₁, derived from the camera axis (so it follows
  ν, φ); ρ is drawn as a transparent sheet seen from its image side — for ν = 60° the face of ρ
  towards O looks down at 30° while the default π rises at 35°, and no viewpoint above the terrain
  sees both faces well. Fig. 2: the ISO 5456-3 dimetric, from outside the tetrahedron L M V T, so
  the axes behind π are dashed. Fig. 3: the orthogonal view along the camera axis, ρ in true
  shape (x to the right, y up). Fig. 4: the isometric drawing from the octant (+, −, +), the end
  at ρ in front: OP₁ inside the solid cylinder and the far end circle's back half dashed.
  Abdel-Messih: a trimetric from above the terrain on O's side of the picture plane (an oblique
  view with the principal plane frontal sees the picture plane open only when its receding axis
  falls on the camera axis's image).
- **Abdel-Messih's proportions.** With the paper's c = 20 cm and h = 1 km the picture would be a
  speck near O. The figures keep c, ν, r′ and θ exactly and draw the scene for a flying height
  h_fig = :data:`HEIGHT_OVER_C` · c (raised if the picture plane's patch needs it to stay above the
  terrain): the picture is then at 1 : 1 of the photograph and the terrain at h_fig/h of the
  ground (every relation of §II–III holds at any h). The circle and the ray are the ones the
  ``abdel-messih-axes`` plate draws: the middle radius of ``radii`` (its distortion applied as
  there, r′ − exaggerate·Δr′) and the ray of ``rays`` nearest 45°.
- **Sizes and lettering.** A figure's natural size is the largest scale 1 : N (N of
  :data:`NATURAL_STEPS` × 10ᵏ) at which it fits a 150 × 200 mm type area, or ``--scale``;
  ``--width`` scales it to a column. Labels are 2.5 mm (ISO 3098's smallest height: a book's
  figure is small), 3.5 mm on a sheet.
"""

from __future__ import annotations

from plates.figures.abdel_messih import AM_SOURCE, FORMAT_OVER_C, HEIGHT_OVER_C, build_am_fig1, build_am_fig2
from plates.figures.common import (
    LABEL_H,
    NATURAL_STEPS,
    PLACEHOLDER,
    SHADE,
    SHADE_2,
    SHEET_LABEL_H,
    SHEET_LABEL_ROOM,
    TYPE_AREA,
    figure_plate,
    natural_scale,
)
from plates.figures.hashish_shebl import (
    HS_SOURCE,
    TERRAIN_AB,
    build_hs_fig1,
    build_hs_fig2,
    build_hs_fig3,
    build_hs_fig4,
)

__all__ = [
    "AM_SOURCE",
    "FORMAT_OVER_C",
    "HEIGHT_OVER_C",
    "HS_SOURCE",
    "LABEL_H",
    "NATURAL_STEPS",
    "PLACEHOLDER",
    "SHADE",
    "SHADE_2",
    "SHEET_LABEL_H",
    "SHEET_LABEL_ROOM",
    "TERRAIN_AB",
    "TYPE_AREA",
    "build_am_fig1",
    "build_am_fig2",
    "build_hs_fig1",
    "build_hs_fig2",
    "build_hs_fig3",
    "build_hs_fig4",
    "figure_plate",
    "natural_scale",
]
