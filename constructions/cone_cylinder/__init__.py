"""``cone-cylinder-intersection``: an oblique cone and an oblique cylinder on circles of the
ground, their curve of intersection by auxiliary planes through the apex parallel to the
cylinder's generators (:mod:`.construction`), against the exact points (:mod:`.analytic`)."""

from constructions.protocol import Construction, Layout, Result

#: the most listed division points whose points are read
MAX_READ = 6

CONE_CYLINDER = Construction.from_package(
    __name__,
    layout=Layout(sheet="A3", table_w=112.0),
    results=tuple(
        Result(f"P{k}{tag}.{a}", label=f"{a}_{{{k}{tag}}}") for k in range(24) for tag in "ab" for a in "XYZ"
    ),
    title="Intersection of a cone and a cylinder",
    source="Monge, Géométrie descriptive (1799), III",
    steps_text=(
        "Draw the cone and the cylinder in plan and elevation.",
        "Draw the line l through the apex parallel to the cylinder's generators; find its trace T.",
        "Divide the cylinder's base circle; the traces TK of the auxiliary planes cut the cone's base.",
        "Intersect the cone's and the cylinder's generators in each plane; read the listed points.",
        "Draw the curve through the points with its visibility.",
    ),
)

CONSTRUCTIONS = (CONE_CYLINDER,)
