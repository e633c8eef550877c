"""The kernel demo: true length of a line, line ∩ plane, rabatment of a plane about its trace,
on fixed given data (:mod:`.construction`). It has no analytic module: ``monge check demo``
checks that its readings are measurements (the same at twice the scale)."""

from constructions.protocol import Construction, Layout, Result, lazy

DEMO = Construction(
    name="demo",
    description="Kernel demo: true length of a line, line ∩ plane, rabatment of a plane about its trace",
    specs=(),
    draft=lazy("constructions.monge_demo.construction:draft"),
    layout=Layout(sheet="A3", table_w=0.0, tall=False),
    results=(Result("AB"), Result("QI"), Result("(M)(I)")),
    title="True length, piercing point, rabatment",
    source="Monge, Géométrie descriptive (1799)",
)

CONSTRUCTIONS = (DEMO,)
