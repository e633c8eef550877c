"""``dihedral-angle``: the angle between two faces that share an edge, by two successive
auxiliary views that show the edge as a point and both faces edge-on."""

from constructions.protocol import Construction, Layout, Result

DIHEDRAL_ANGLE = Construction.from_package(
    __name__,
    # the auxiliary views derived from the plan move with it when the views are stacked
    layout=Layout(sheet="A3", table_w=112.0, plan_views=("plan", "plan-1", "plan-2")),
    results=(Result("angle_deg", "deg", label="∠(ABC, ABD)", formula="abs(angle)"),),
    title="Angle between two faces with a common edge",
    source="Wellman, Technical Descriptive Geometry (1957): the edge-line method, by the point view of the edge",
    steps_text=(
        "Draw the auxiliary view that shows the edge AB in true length.",
        "Draw the auxiliary view that shows AB as a point: both faces show edge-on.",
        "Read the angle between the two faces' edge views.",
    ),
)

CONSTRUCTIONS = (DIHEDRAL_ANGLE,)
