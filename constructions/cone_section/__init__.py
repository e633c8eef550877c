"""``cone-section``: a right circular cone with a vertical axis cut by a plane given by its traces —
the section (ellipse, parabola or hyperbola) in plan and elevation by auxiliary horizontal planes,
and its true shape by rabatment (:mod:`.construction`; exact solution in :mod:`.analytic`)."""

from constructions.protocol import Construction, Layout, Result, lazy

CONE_SECTION = Construction.from_package(
    __name__,
    table=lazy("constructions.cone_section.analytic:table"),
    layout=Layout(sheet="A3", table_w=112.0, plan_views=("plan", "aux")),
    results=(
        Result("alpha", "deg", label="α", formula="abs(alpha)"),
        Result("phi", "deg", label="φ", formula="abs(phi)"),
        Result("a", label="a"),
        Result("b", label="b"),
        Result("p", label="p"),
        Result("centre.X", label="X_O", reading="X_O"),
        Result("centre.Y", label="Y_O", reading="Y_O"),
        Result("centre.Z", label="Z_O", reading="Z_O"),
        Result("vertex.X", label="X_V", reading="X_A"),
        Result("vertex.Y", label="Y_V", reading="Y_A"),
        Result("vertex.Z", label="Z_V", reading="Z_A"),
    ),
    title="Plane section of a cone of revolution",
    source="Monge, Géométrie descriptive (1799), III; Wellman (1948)",
)

CONSTRUCTIONS = (CONE_SECTION,)
