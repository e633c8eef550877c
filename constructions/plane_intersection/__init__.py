"""``plane-intersection``: the common segment of two crossing triangles, from the points where
edges pierce the other triangle, and the visibility of the edges (:mod:`.construction`), against
the exact points (:mod:`.analytic`)."""

from constructions.protocol import Construction, Layout, point_results

PLANE_INTERSECTION = Construction.from_package(
    __name__,
    layout=Layout(sheet="A3", table_w=112.0),
    results=point_results("M", "N"),
    title="Intersection of two triangles",
    source="Monge, Géométrie descriptive (1799)",
    steps_text=(
        "Draw the two triangles ABC and DEF by their vertices in plan and elevation.",
        "Find where edges pierce the other triangle (projecting planes): M and N; draw MN and read them.",
        "Decide the visibility of every edge in each view; dash the hidden parts.",
    ),
)

CONSTRUCTIONS = (PLANE_INTERSECTION,)
