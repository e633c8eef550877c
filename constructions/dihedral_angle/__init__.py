"""``dihedral-angle``: the angle between two faces that share an edge, by two successive
auxiliary views that show the edge as a point and both faces edge-on."""

from constructions.dihedral_angle import params
from constructions.protocol import Construction, Layout, Result, lazy

DIHEDRAL_ANGLE = Construction(
    name=params.NAME,
    description=params.DESCRIPTION,
    specs=params.SPECS,
    draft=lazy("constructions.dihedral_angle.construction:draft"),
    solve=lazy("constructions.dihedral_angle.analytic:solve"),
    validate=lazy("constructions.dihedral_angle.validate:validate"),
    # the auxiliary views derived from the plan move with it when the views are stacked
    layout=Layout(sheet="A3", table_w=112.0, plan_views=("plan", "plan-1", "plan-2")),
    results=(Result("angle_deg", "deg", label="∠(ABC, ABD)", formula="abs(angle)"),),
    sample=lazy("constructions.dihedral_angle.sampler:sample"),
    title="Angle between two faces with a common edge",
    source="Wellman, Technical Descriptive Geometry (1957): the edge-line method, by the point view of the edge",
    steps_text=(
        "Draw the auxiliary view that shows the edge AB in true length.",
        "Draw the auxiliary view that shows AB as a point: both faces show edge-on.",
        "Read the angle between the two faces' edge views.",
    ),
)

CONSTRUCTIONS = (DIHEDRAL_ANGLE,)
