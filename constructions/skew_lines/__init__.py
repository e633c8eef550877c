"""``skew-lines``: the shortest distance between two skew lines and their common perpendicular,
by two successive auxiliary views that show one line as a point."""

from constructions.protocol import Construction, Layout, Result, point_results

SKEW_LINES = Construction.from_package(
    __name__,
    # the auxiliary views derived from the plan move with it when the views are stacked
    layout=Layout(sheet="A3", table_w=112.0, plan_views=("plan", "plan-1", "plan-2")),
    results=(
        Result("distance", label="|MN|"),
        *point_results("M", "N"),
    ),
    title="Shortest distance between two skew lines",
    source="Wellman, Technical Descriptive Geometry (1957): the line method, by the point view of a line",
    steps_text=(
        "Draw the auxiliary view that shows AB in true length (fold parallel to A′B′).",
        "Draw the auxiliary view that shows AB as a point (fold perpendicular to A₁B₁).",
        "Draw the common perpendicular MN in the point view and read its length.",
        "Carry M and N back to the plan and the elevation.",
    ),
)

CONSTRUCTIONS = (SKEW_LINES,)
