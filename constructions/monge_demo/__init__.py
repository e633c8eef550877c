"""The kernel demo: true length of a line, line ∩ plane, rabatment of a plane about its trace,
on given data that are parameters (defaults: the kernel's example; :mod:`.construction`). It has no analytic module: ``monge check demo``
checks that its readings are measurements (the same at twice the scale)."""

from constructions.params import Spec
from constructions.protocol import Construction, Layout, Result, lazy

SPECS = (
    Spec("A", "vector", (10.0, -40.0, 30.0), "end point A of the line = (X, Y, Z)", size=3),
    Spec("B", "vector", (38.0, 28.0, 8.0), "end point B of the line = (X, Y, Z)", size=3),
    Spec("M", "float", -60.0, "Y of the point M where the traces of α meet the ground line"),
    Spec("H", "vector", (45.0, -5.0), "a point of the horizontal trace h_α = (X, Y)", size=2),
    Spec("V", "vector", (-30.0, 40.0), "a point of the vertical trace v_α = (Y, Z)", size=2),
    Spec("Q", "vector", (30.0, 40.0, 20.0), "the point Q whose distance to I is read = (X, Y, Z)", size=3),
)

DEMO = Construction(
    name="demo",
    description="Kernel demo: true length of a line, line ∩ plane, rabatment of a plane about its trace",
    specs=SPECS,
    draft=lazy("constructions.monge_demo.construction:draft"),
    layout=Layout(sheet="A3", table_w=0.0, tall=False),
    results=(Result("AB"), Result("QI"), Result("(M)(I)")),
    sample=lazy("constructions.monge_demo.sampler:sample"),
    title="True length, piercing point, rabatment",
    source="Monge, Géométrie descriptive (1799)",
)

CONSTRUCTIONS = (DEMO,)
