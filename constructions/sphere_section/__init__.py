"""``sphere-section``: a sphere cut by a plane given by its traces — the circle in plan and
elevation (ellipses, dashed where hidden) by auxiliary horizontal planes, and in true size by
rabatment (:mod:`.construction`; exact solution in :mod:`.analytic`)."""

from constructions.protocol import Construction, Layout, Result, lazy

SPHERE_SECTION = Construction.from_package(
    __name__,
    table=lazy("constructions.sphere_section.analytic:table"),
    layout=Layout(sheet="A3", table_w=112.0, plan_views=("plan", "aux")),
    results=(
        Result("radius", label="ρ"),
        Result("centre.X", label="X_K", reading="X_K"),
        Result("centre.Y", label="Y_K", reading="Y_K"),
        Result("centre.Z", label="Z_K", reading="Z_K"),
    ),
    title="Plane section of a sphere",
    source="Monge, Géométrie descriptive (1799), III; Wellman (1948)",
)

CONSTRUCTIONS = (SPHERE_SECTION,)
