"""``monge check abdel-messih``: the ellipse axes and the ray angles read on the sheet, against the
paper's equations and a brute-force projection.

For every radius r′ of ``radii`` (built with r′ − K·Δr′ when a distortion table is given, §IV):

- **analytic**: steps i)–v) in the map-scale form (:func:`analytic.axes_map`, via the solver);
- **graphical**: the same steps drafted on the sheet (:mod:`.construction`) and read with the
  scale — y_A₁, y_A₂, y_M, y′_M′, x′_B′, a, b;
- **brute force**: points of the circle k′ centrally projected through O onto the ground and a
  conic fitted to them (:func:`analytic.project_circle_to_map`, :func:`analytic.fit_conic`):
  centre, semi-axes, and so y_A₁ = y_M − a, y_A₂ = y_M + a.

Rays, both directions of eq. (5), each drafted through the side view and read with the
protractor: map → image for every map ray θ of ``rays`` (θ′ drafted against θ′ of eq. 5), and
image → map — the direction of the nets, whose image rays are the given pencil — for every
image ray θ′ of ``image_rays`` (θ drafted against θ of eq. 5, tan θ = cos ν·tan θ′; default
0°, 10°, …, 350° when the parameters have no such key, as the solver's have not). With exact
drafting the graphical values agree with the analytic ones to about 1e-13 (tested to 1e-9).

``--pencil σ``: the axis construction re-drawn ``samples`` times per radius with the kernel's
pencil model (every hand movement noisy: σ mm for points and lengths, σ_angle = σ / 50 mm in
radians for directions and angles; :mod:`constructions.checking`), at the drawing scale of the
axes plate (``--scale``); per radius the exact graphical value minus the analytic one, mean,
standard deviation and 95 % interval of y_M, a and b. :func:`study` is the axes plate's drawing
(the middle radius and its ray) for the error budget, the target scale and the warning.

This module compares the paths, so it imports both; the graphical path itself never imports
the analytic one.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from typing import Any

from constructions.abdel_messih import analytic, construction, scratch, solver
from constructions.abdel_messih.params import NAME
from constructions.checking import SPOILT, Study, conditioning, pencil_report
from constructions.guard import guarded
from constructions.protocol import flat
from drafting.core.errors import GeometryError, UserError
from drafting.core.record import field, record
from drafting.dg.monge import MongeFrame
from drafting.sheet import Scale, Sheet, parse_scale
from drafting.tools.instruments import Pencil
from drafting.tools.steps import protocol

#: the quantities compared per radius (map cm, image cm)
KEYS = ("yA1", "yA2", "yM", "yM_image", "xB_image", "a", "b")
NAMES = {
    "yA1": "y_A₁",
    "yA2": "y_A₂",
    "yM": "y_M",
    "yM_image": "y′_M′",
    "xB_image": "x′_B′",
    "a": "a",
    "b": "b",
}
BRUTE_SAMPLES = 720


def frame_for(values: Mapping[str, Any], scale_text: str | None) -> MongeFrame:
    """The frame of the axes construction at ``scale_text``; ``auto`` (or None) is the axes
    plate's on its default sheet (the construction's layout)."""
    from constructions.abdel_messih import ABDEL_MESSIH

    return ABDEL_MESSIH.frame(values, parse_scale(scale_text or "auto"))


def brute_force(values: Mapping[str, Any], r: float) -> dict[str, Any]:
    """The circle of radius r′ projected point by point and a conic fitted (map cm)."""
    c, h, n = float(values["c"]), float(values["h"]), float(values["n"])
    nu = math.radians(float(values["nu"]))
    pts = analytic.project_circle_to_map(c, h, nu, n, r, samples=BRUTE_SAMPLES, min_depth=1e-3)
    fit = analytic.fit_conic(pts)
    out: dict[str, Any] = {"conic": fit.kind}
    if fit.kind == "ellipse":
        assert fit.centre is not None and fit.semi_axis_y is not None
        yM, a = fit.centre[1], fit.semi_axis_y
        out.update({"yA1": yM - a, "yA2": yM + a, "yM": yM, "a": a, "b": fit.semi_axis_x})
        out["x_centre"] = fit.centre[0]
    return out


@record
class Report:
    """The check's results: per radius and per ray (map → image in ``rays``, image → map in
    ``image_rays``), and the pencil statistics if asked for."""

    map_scale: str
    ellipses: list[dict[str, Any]]
    rays: list[dict[str, Any]]
    pencil: dict[str, Any] | None
    image_rays: list[dict[str, Any]] = field(default_factory=list)

    def as_json(self) -> dict[str, Any]:
        return {
            "map_scale": self.map_scale,
            "ellipses": self.ellipses,
            "rays": self.rays,
            "image_rays": self.image_rays,
            "pencil": self.pencil,
        }

    @property
    def max_ellipse_diff(self) -> float:
        """The largest |graphical − analytic| over every radius and quantity (cm)."""
        return max((e["max_abs_diff"] or 0.0 for e in self.ellipses), default=0.0)

    @property
    def max_ray_diff(self) -> float:
        """The largest |drafted − eq. 5| over both directions (degrees)."""
        return max((abs(r["diff_deg"]) for r in (*self.rays, *self.image_rays)), default=0.0)

    def table(self) -> str:
        w = 13
        head = f"{'':<14}" + "".join(f"{NAMES[k]:>{w}}" for k in KEYS)
        lines = [
            "Abdel-Messih, steps i)–v): analytic (eqs.), graphical (read on the sheet), brute force "
            f"(projection + conic fit); map cm, image cm; map scale {self.map_scale}",
            "",
            head,
        ]
        for e in self.ellipses:
            rc = e["r_corrected"]
            corr = f", r′ − Δr′ = {rc:.6f}" if rc != e["r_image"] else ""
            lines.append(f"r′ = {e['r_image']:g} cm{corr}: {e['conic']['analytic']}")
            for row, key in (
                ("analytic", "analytic"),
                ("graphical", "graphical"),
                ("brute force", "brute_force"),
            ):
                vals = e[key] or {}
                cells = "".join(_cell(vals.get(k), w) for k in KEYS)
                lines.append(f"  {row:<12}{cells}")
            diff = e["graphical_minus_analytic"]
            lines.append(f"  {'gr − an':<12}" + "".join(_cell(diff.get(k), w, exp=True) for k in KEYS))
            bf = e["brute_force"] or {}
            bdiff = {k: bf[k] - e["analytic"][k] for k in bf if k in e["analytic"]}
            lines.append(f"  {'bf − an':<12}" + "".join(_cell(bdiff.get(k), w, exp=True) for k in KEYS))
        lines.append("")
        lines.append(f"max |graphical − analytic| = {self.max_ellipse_diff:.1e} cm")
        lines.append("")
        lines.append(
            "Rays: θ at H (map), θ′ at H′ (image) by eq. (5) and drafted, read with the protractor [°]"
        )
        lines.append("map → image: θ given (rays), θ′")
        lines.append(f"{'θ':>8}{'eq. (5)':>13}{'drafted':>13}{'diff':>10}")
        for r in self.rays:
            lines.append(
                f"{r['theta_map_deg']:>8g}{r['analytic_deg']:>13.6f}{r['graphical_deg']:>13.6f}{r['diff_deg']:>10.1e}"
            )
        if self.image_rays:
            lines.append("image → map: θ′ given (image_rays), θ")
            lines.append(f"{'θ′':>8}{'eq. (5)':>13}{'drafted':>13}{'diff':>10}")
            for r in self.image_rays:
                lines.append(
                    f"{r['theta_image_deg']:>8g}{r['analytic_deg']:>13.6f}{r['graphical_deg']:>13.6f}"
                    f"{r['diff_deg']:>10.1e}"
                )
        lines.append(f"max |drafted − eq. (5)| = {self.max_ray_diff:.1e}° (both directions)")
        if self.pencil:
            p = self.pencil
            lines.append("")
            lines.append(
                f"pencil Monte Carlo: {p['samples']} noisy drawings per radius at {p['scale']}, "
                f"σ = {p['sigma_mm']:g} mm, σ_angle = {p['sigma_deg']:.3f}°, seed {p['seed']}; map and image cm"
            )
            lines.append(f"  {p['failed']} spoilt ({SPOILT.partition(': ')[2]})")
            lines.append(
                f"{'r′':>6}{'':>4}{'exact−an':>10}{'mean':>11}{'std':>10}{'95% from':>11}{'to':>10}{'±':>9}{'analytic':>11}"
            )
            for r_key, stats in p["stats"].items():
                for k, st in stats.items():
                    lo, hi = st["ci95"]
                    d = st.get("exact_minus_analytic")
                    lines.append(
                        f"{r_key:>6}{k:>4}{'–' if d is None else f'{d:.1e}':>10}{st['mean']:>11.4f}{st['std']:>10.4f}"
                        f"{lo:>11.4f}{hi:>10.4f}{st['half95']:>9.4f}{st['analytic']:>11.4f}"
                    )
        return "\n".join(lines)


def _cell(v: Any, w: int, exp: bool = False) -> str:
    if v is None:
        return f"{'-':>{w}}"
    return f"{v:>{w}.1e}" if exp else f"{v:>{w}.6f}"


def check(
    values: Mapping[str, Any],
    *,
    pencil: float | None = None,
    samples: int = 1000,
    seed: int = 0,
    scale: str | None = None,
) -> Report:
    """Analytic, graphical (exact drafting) and brute force per radius; eq. (5) against the drafted
    rays; with ``pencil`` (σ in sheet mm), the Monte Carlo of the axis construction."""
    vals = dict(values)
    an = solver.solve(vals)
    c, nu, n = float(vals["c"]), float(vals["nu"]), float(vals["n"])
    ellipses = []
    for e in an["ellipses"]:
        r, rc = e["r_image"], e["r_corrected"]
        gr = guarded(NAME, construction.axes, construction.Given(c, nu, n, r, r - rc))
        bf = brute_force(vals, rc)
        an_vals = {k: e[k] for k in KEYS} if e["conic"] == "ellipse" else {"yA1": e["yA1"]}
        gr_vals = {k: gr[k] for k in KEYS if gr[k] is not None}
        bf_vals = {k: bf[k] for k in KEYS if k in bf}
        diff = {k: gr_vals[k] - an_vals[k] for k in an_vals if k in gr_vals}
        ellipses.append(
            {
                "r_image": r,
                "r_corrected": rc,
                "conic": {"analytic": e["conic"], "graphical": gr["conic"], "brute_force": bf["conic"]},
                "analytic": an_vals,
                "graphical": gr_vals,
                "brute_force": bf_vals or None,
                "graphical_minus_analytic": diff,
                "max_abs_diff": max((abs(v) for v in diff.values()), default=None),
            }
        )
    thetas = [float(t) for t in vals["rays"]]
    drafted = guarded(NAME, scratch.image_angles, c, nu, n, thetas)
    rays = [
        {
            "theta_map_deg": t,
            "analytic_deg": ray["theta_image_deg"],
            "graphical_deg": g,
            "diff_deg": g - ray["theta_image_deg"],
        }
        for t, g, ray in zip(thetas, drafted, an["rays"], strict=True)
    ]
    images = [float(t) for t in vals.get("image_rays", construction.EVERY_10)]
    drafted_map = guarded(NAME, scratch.map_angles, c, nu, n, images)
    image_rays = []
    for t, g in zip(images, drafted_map, strict=True):
        want = eq5_map_angle(t, float(vals["nu"]))
        image_rays.append(
            {"theta_image_deg": t, "analytic_deg": want, "graphical_deg": g, "diff_deg": g - want}
        )
    mc = None
    if pencil is not None and pencil > 0:
        mc = monte_carlo(vals, an, pencil, samples, seed, scale)
    return Report(an["map_scale"], ellipses, rays, mc, image_rays)


def eq5_map_angle(theta_image: float, nu: float) -> float:
    """Eq. (5) solved for the map angle (degrees): tan θ = cos ν·tan θ′, θ in the quadrant of
    θ′ (:func:`analytic.eq5_image_angle` is its inverse), within 90° of θ′."""
    t = math.radians(theta_image)
    out = math.degrees(math.atan2(math.sin(t) * math.cos(math.radians(nu)), math.cos(t)))
    return out + 360.0 * round((theta_image - out) / 360.0)


def monte_carlo(
    values: Mapping[str, Any],
    an: Mapping[str, Any],
    sigma_mm: float,
    samples: int,
    seed: int,
    scale_text: str | None,
) -> dict[str, Any]:
    """The axis construction re-drawn ``samples`` times per radius with the pencil: per radius
    the teacher's statistics of y_M, a and b (:func:`constructions.checking.pencil_report`)."""
    c, nu, n = float(values["c"]), float(values["nu"]), float(values["n"])
    frame = frame_for(values, scale_text)
    stats: dict[str, Any] = {}
    failed = 0
    report: dict[str, Any] = {}
    for e in an["ellipses"]:
        if e["conic"] != "ellipse":
            continue
        r, rc = e["r_image"], e["r_corrected"]
        given = construction.Given(c, nu, n, r, r - rc)

        def draw(frame: MongeFrame, pencil: Pencil, given: construction.Given = given) -> dict[str, float]:
            return _ellipse(guarded(NAME, construction.solve, given, frame, pencil)[1])

        st = Study(
            f"r′ = {r:g} cm",
            values,
            draw,
            lambda scale: frame,
            ("yM", "a", "b"),
            {"yM": "cm", "a": "cm", "b": "cm"},
            {k: e[k] for k in ("yM", "a", "b")},
        )
        try:
            report = pencil_report(st, sigma_mm, samples, seed, frame)
        except UserError:
            raise UserError(
                f"σ = {sigma_mm} mm: every noisy drawing of r′ = {r:g} was spoilt; use a smaller σ"
            ) from None
        failed += report["failed"]
        stats[f"{r:g}"] = report["stats"]
    return {
        **{k: v for k, v in report.items() if k not in ("construction", "stats")},
        "failed": failed,
        "stats": stats,
    }


def _ellipse(res: Mapping[str, Any]) -> dict[str, float]:
    if res["conic"] != "ellipse":  # the noisy drawing lost the ellipse: spoilt
        raise GeometryError("the noisy drawing's conic is not an ellipse")
    return {k: float(res[k]) for k in ("yM", "a", "b")}


#: the results of the axes plate's drawing whose spread tells that it is ill-conditioned
CONDITION_LIMITS = {
    "a": ("rel", 0.05),
    "b": ("rel", 0.05),
    "theta_map_deg": ("abs", 2.0),
    "theta_image_deg": ("abs", 2.0),
}
RAYS = {"theta_map_deg", "theta_image_deg"}


def study(values: Mapping[str, Any], *, with_analytic: bool = True) -> Study:
    """The axes plate's drawing for the Monte Carlo: the middle radius and the ray nearest 45°
    (:func:`construction.plate_given`), its results in cm and degrees against the analytic ones
    (``with_analytic`` false leaves the analytic values out of the study; its keys and the conic
    still come from eqs. i)–v): this module compares the two paths and is on no plate's path)."""
    from constructions.abdel_messih import ABDEL_MESSIH

    vals = dict(values)
    given = construction.plate_given(vals)
    e = analytic.axes_map(given.c, math.radians(given.nu), given.n, given.r - given.dr)
    keys = [k for k in construction.KEYS if getattr(e, k) is not None]
    an: dict[str, float] = {k: float(getattr(e, k)) for k in keys}
    if given.theta is not None:
        an["theta_image_deg"] = math.degrees(
            analytic.eq5_image_angle(math.radians(given.theta), math.radians(given.nu))
        )
    if given.theta_image is not None:
        an["theta_map_deg"] = eq5_map_angle(given.theta_image, given.nu)

    def draw(frame: MongeFrame, pencil: Pencil) -> dict[str, float]:
        res = guarded(NAME, construction.solve, given, frame, pencil)[1]
        if res["conic"] != e.conic:
            raise GeometryError(f"the noisy drawing's conic is a {res['conic']}, not a {e.conic}")
        return flat(res, list(an))

    def fits(scale: Scale, sheet: Sheet) -> bool:
        try:
            ABDEL_MESSIH.place(vals, sheet, scale)
        except UserError:
            return False
        return True

    done = guarded(NAME, construction.solve, given, ABDEL_MESSIH.frame(vals, Scale(1.0, "1:1")))[0]
    return Study(
        ABDEL_MESSIH.name,
        vals,
        draw,
        lambda scale: ABDEL_MESSIH.frame(vals, scale),
        tuple(an),
        {k: "deg" if k in RAYS else "cm" for k in an},
        an if with_analytic else None,
        steps=tuple(s.number for s in done),
        fits=fits,
        limits={k: v for k, v in CONDITION_LIMITS.items() if k in an},
        labels={**NAMES, "theta_map_deg": "θ", "theta_image_deg": "θ′"},
    )


def warning(values: Mapping[str, Any], frame: MongeFrame | None = None) -> str | None:
    """One line when the axes plate's drawing is ill-conditioned for a careful pencil, else ``None``."""
    return conditioning(study(values), frame=frame)


def protocol_text(values: Mapping[str, Any]) -> str:
    """``monge protocol abdel-messih``: the protocol of the axes plate's construction."""
    from constructions.abdel_messih import ABDEL_MESSIH

    return protocol(ABDEL_MESSIH.place(values).steps)
