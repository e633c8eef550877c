"""The developments: a right prism, pyramid, cylinder and cone of revolution cut by a
frontal-projecting plane α — the section in both views and in true shape, the true lengths of the
edges (generators) below the cut, and the development of the part below the cut with the cut line
on it, to print at 1:1 (``--tile A4``), cut out and fold (:mod:`.upright`, :mod:`.apex`; the
exact values in :mod:`.analytic`)."""

from collections.abc import Callable, Mapping
from typing import Any

from constructions.developments import params
from constructions.protocol import Construction, Layout, Result, lazy

#: the true lengths below the cut, as the development shows them: edge A from its base point A to
#: its cut point 1 (a polygon's at most 12 vertices), generator i (a circle's at most 24 parts)
_LENGTHS = tuple(Result(f"l{i}", label=f"|{'ABCDEFGHIJKL'[i - 1]}{i}|") for i in range(1, 13))
_CURVED = tuple(Result(f"l{i}", label=f"l{i}") for i in range(1, params.MAX_N + 1))
#: the drawing fitted into the whole frame less the title block and a column 140 × 150 mm in a
#: corner for the results table (and, on a worksheet's key, the answer table under it): the
#: development needs the width at 1:1
LAYOUT = Layout(
    sheet="A3", table_w=140.0, free=True, tall=False, table_h=150.0, plan_views=("plan", "aux", "true1")
)
SOURCE = "Wellman, Technical Descriptive Geometry (1948), ch. 16"


def _validate(solid: str) -> Callable[[Mapping[str, Any]], None]:
    """The validation of ``development-SOLID`` (the validate module imported on first call)."""
    check = lazy("constructions.developments.validate:validate")
    return lambda values: check(values, solid)


DEVELOPMENT_PRISM = Construction(
    name="development-prism",
    description="Development of a right prism cut by an oblique plane: the section, its true shape, the net",
    specs=params.PRISM,
    draft=lazy("constructions.developments.construction:draft_prism"),
    solve=lazy("constructions.developments.analytic:solve_prism"),
    validate=_validate("prism"),
    layout=LAYOUT,
    results=(*_LENGTHS, Result("perimeter", label="perimeter (stretch-out)")),
    sample=lazy("constructions.developments.sampler:sample_prism"),
    title="Development of a truncated right prism",
    source=SOURCE,
    steps_text=(
        "Draw the prism in plan and elevation and the plane α by its traces.",
        "Find the cut points of the edges on v_α and the true shape of the section in an auxiliary view ∥ v_α.",
        "Develop the part below the cut on the stretch-out line; read the edges' lengths and the perimeter.",
    ),
)

DEVELOPMENT_CYLINDER = Construction(
    name="development-cylinder",
    description="Development of a cylinder of revolution cut by an oblique plane: the section, its true shape, the net",
    specs=params.CYLINDER,
    draft=lazy("constructions.developments.construction:draft_cylinder"),
    solve=lazy("constructions.developments.analytic:solve_cylinder"),
    validate=_validate("cylinder"),
    layout=LAYOUT,
    results=(*_CURVED, Result("width", label="width")),
    sample=lazy("constructions.developments.sampler:sample_cylinder"),
    title="Development of a truncated cylinder",
    source=SOURCE,
    steps_text=(
        "Draw the cylinder in plan and elevation, divide its base into n equal parts, draw α by its traces.",
        "Find the cut generators on v_α and the true shape of the section in an auxiliary view ∥ v_α.",
        "Develop the part below the cut (the arcs rectified); read the generators' lengths and the width.",
    ),
)

DEVELOPMENT_PYRAMID = Construction(
    name="development-pyramid",
    description="Development of a right pyramid cut by an oblique plane: true lengths by revolution, the section, the net",
    specs=params.PYRAMID,
    draft=lazy("constructions.developments.construction:draft_pyramid"),
    solve=lazy("constructions.developments.analytic:solve_pyramid"),
    validate=_validate("pyramid"),
    layout=LAYOUT,
    results=(*_LENGTHS, Result("edge", label="lateral edge |SA|")),
    sample=lazy("constructions.developments.sampler:sample_pyramid"),
    title="Development of a truncated right pyramid",
    source=SOURCE,
    steps_text=(
        "Draw the pyramid in plan and elevation and the plane α by its traces.",
        "Find the true lengths of the edges below the cut by revolution about the axis, and the section in the plan.",
        "Draw the true shape of the section; develop the part below the cut; read the edges' lengths.",
    ),
)

DEVELOPMENT_CONE = Construction(
    name="development-cone",
    description="Development of a cone of revolution cut by an oblique plane: true lengths by revolution, the section, the net",
    specs=params.CONE,
    draft=lazy("constructions.developments.construction:draft_cone"),
    solve=lazy("constructions.developments.analytic:solve_cone"),
    validate=_validate("cone"),
    layout=LAYOUT,
    results=(
        *_CURVED,
        Result("slant", label="slant |SA|"),
        # the protractor's reading from the radius S1 produced beyond S to the seam's radius
        # (constructions.developments.apex.SECTOR_PAST), θ − 180°: a sector may exceed 180°
        Result("sector_deg", "deg", label="sector θ", formula="180 + sector_past"),
    ),
    sample=lazy("constructions.developments.sampler:sample_cone"),
    title="Development of a truncated cone",
    source=SOURCE,
    steps_text=(
        "Draw the cone in plan and elevation, divide its base into n equal parts, draw α by its traces.",
        "Find the generators' true lengths below the cut by revolution, the section in the plan and in true shape.",
        "Develop the part below the cut as a sector; read the generators' lengths, the slant and the sector's angle θ.",
    ),
)

CONSTRUCTIONS = (DEVELOPMENT_PRISM, DEVELOPMENT_PYRAMID, DEVELOPMENT_CYLINDER, DEVELOPMENT_CONE)
