"""``prism-pyramid-intersection``: the penetration line of a vertical prism and a pyramid by the
piercing points of their edges, with visibility (:mod:`.construction`), against the exact
edge–face intersections (:mod:`.analytic`)."""

from constructions.protocol import Construction, Layout, Result

#: the most points the table lists (the penetration line of two triangular solids has at most 12)
MAX_POINTS = 12

PRISM_PYRAMID = Construction.from_package(
    __name__,
    layout=Layout(sheet="A3", table_w=112.0),
    # X₁ is X of the point 1″ on the sheet
    results=tuple(
        Result(f"I{i + 1}.{a}", label=f"{a}_{{{i + 1}}}") for i in range(MAX_POINTS) for a in "XYZ"
    ),
    title="Penetration of a prism and a pyramid",
    source="Monge, Géométrie descriptive (1799), §§ 30–34",
    steps_text=(
        "Draw the pyramid VABC and the vertical prism DEF in plan and elevation.",
        "Find where the pyramid's edges pierce the prism's walls (edge-on in the plan).",
        "Find where the prism's vertical edges pierce the pyramid's faces, by horizontals of the faces.",
        "Join the points in order along the penetration line; read their coordinates.",
        "Draw the united solids with their visibility.",
    ),
)

CONSTRUCTIONS = (PRISM_PYRAMID,)
