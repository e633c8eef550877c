"""``line-traces``: the horizontal and vertical traces of a line given by two points, and the
quadrants it passes through (:mod:`.construction`), against the exact values (:mod:`.analytic`)."""

from constructions.line_traces import params
from constructions.protocol import Construction, Layout, Result, lazy

LINE_TRACES = Construction(
    name=params.NAME,
    description=params.DESCRIPTION,
    specs=params.SPECS,
    draft=lazy("constructions.line_traces.construction:draft"),
    solve=lazy("constructions.line_traces.analytic:solve"),
    validate=lazy("constructions.line_traces.validate:validate"),
    layout=Layout(sheet="A3", table_w=112.0),
    results=(
        Result("H.X", label="X_H"),
        Result("H.Y", label="Y_H"),
        Result("H.Z", label="Z_H"),
        Result("V.X", label="X_V"),
        Result("V.Y", label="Y_V"),
        Result("V.Z", label="Z_V"),
    ),
    sample=lazy("constructions.line_traces.sampler:sample"),
    title="Traces of a line",
    source="Monge, Géométrie descriptive (1799)",
    steps_text=(
        "Draw the plan and the elevation of the line AB.",
        "Find its horizontal trace H and its vertical trace V; read their coordinates.",
        "Name the quadrants the line passes through; draw the part in the first quadrant continuous.",
    ),
)

CONSTRUCTIONS = (LINE_TRACES,)
