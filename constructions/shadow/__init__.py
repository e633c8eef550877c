"""``shadow``: the shadows on the planes of projection of a segment and of a square prism
standing on H, under the conventional light of descriptive geometry."""

from constructions.protocol import Construction, Layout, Result
from constructions.shadow import params

SHADOW = Construction.from_package(
    __name__,
    layout=Layout(sheet="A3", table_w=112.0),
    results=tuple(Result(f"{p}_s.{axis}", label=f"{axis} of {p}ₛ") for p in params.POINTS for axis in "XYZ"),
    title="Shadows of a segment and a prism",
    source="Monge, Géométrie descriptive (1799), § 130 ff.: shadows under the conventional light",
    steps_text=(
        "Draw the light rays at 45° through the segment's ends; find their shadows on H or V.",
        "Join the shadows, breaking the line at the ground line if they fall on different planes.",
        "Find the shadows of the prism's top corners and draw its shadow line.",
    ),
)

CONSTRUCTIONS = (SHADOW,)
