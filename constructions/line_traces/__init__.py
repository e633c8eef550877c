"""``line-traces``: the horizontal and vertical traces of a line given by two points, and the
quadrants it passes through (:mod:`.construction`), against the exact values (:mod:`.analytic`)."""

from constructions.protocol import Construction, Layout, point_results

LINE_TRACES = Construction.from_package(
    __name__,
    layout=Layout(sheet="A3", table_w=112.0),
    results=point_results("H", "V"),
    title="Traces of a line",
    source="Monge, Géométrie descriptive (1799)",
    steps_text=(
        "Draw the plan and the elevation of the line AB.",
        "Find its horizontal trace H and its vertical trace V; read their coordinates.",
        "Name the quadrants the line passes through; draw the part in the first quadrant continuous.",
    ),
)

CONSTRUCTIONS = (LINE_TRACES,)
