"""``plane-intersection``: the common segment of two crossing triangles, from the points where
edges pierce the other triangle, and the visibility of the edges (:mod:`.construction`), against
the exact points (:mod:`.analytic`)."""

from constructions.plane_intersection import params
from constructions.protocol import Construction, Layout, lazy, point_results

PLANE_INTERSECTION = Construction(
    name=params.NAME,
    description=params.DESCRIPTION,
    specs=params.SPECS,
    draft=lazy("constructions.plane_intersection.construction:draft"),
    solve=lazy("constructions.plane_intersection.analytic:solve"),
    validate=lazy("constructions.plane_intersection.validate:validate"),
    layout=Layout(sheet="A3", table_w=112.0),
    results=point_results("M", "N"),
    sample=lazy("constructions.plane_intersection.sampler:sample"),
    title="Intersection of two triangles",
    source="Monge, Géométrie descriptive (1799)",
    steps_text=(
        "Draw the two triangles ABC and DEF by their vertices in plan and elevation.",
        "Find where edges pierce the other triangle (projecting planes): M and N; draw MN and read them.",
        "Decide the visibility of every edge in each view; dash the hidden parts.",
    ),
)

CONSTRUCTIONS = (PLANE_INTERSECTION,)
