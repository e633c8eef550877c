"""Plate ``abdel-messih-map-net``: the map net at the paper's scale 1 : h/(n·c) (drafted by
:func:`constructions.abdel_messih.nets.draft_map_net`), with a column for the distortion plot,
the ellipse and rays tables and the notes."""

from __future__ import annotations

import math
from collections.abc import Mapping
from typing import Any

from constructions.abdel_messih.nets import (
    MAP,
    NET_LABEL_H,
    MapNetData,
    NetRays,
    draft_map_net,
    map_net_data,
)
from drafting.core.errors import UserError
from drafting.sheet import (
    Rect,
    Scale,
    Sheet,
    TitleBlock,
    default_scale_bar,
    drawing_area,
    freetext,
)
from drafting.sheet.plate import Plate, Table, ViewInfo
from drafting.tools.instruments import Drafter
from plates.abdel_messih.plot import PLOT_H, distortion_plot
from plates.abdel_messih.shared import (
    NET_MARGIN,
    crowded_note,
    exaggeration_note,
    fmt,
    largest_fitting,
    outside_note,
    pencil_text,
    radii_note,
    ray_table,
)

PLOT_COLUMN = 190.0  #: width (mm) of the column beside the map net: plot, table, notes


def terrain_scale(N: float, k: float) -> Scale:
    """The map's terrain scale 1 : N·k, in terrain metres per sheet mm."""
    den = N * k
    text = f"1:{round(den)}" if math.isclose(den, round(den), rel_tol=1e-12) else f"1:{den:.10g}"
    return Scale(den / 1000.0, text)


def full_scale(values: Mapping[str, Any]) -> Scale:
    """The scale ``--sheet auto`` wants the map net at, or larger: its full scale 1 : h/(n·c),
    the map cm at 10 mm (its ``--scale`` is a terrain scale)."""
    from constructions.abdel_messih.params import map_scale_denominator

    n_c = map_scale_denominator(float(values["c"]), float(values["h"]), float(values["n"]))
    return terrain_scale(n_c, 1.0)


def build_map_net(values: dict[str, Any], sheet: Sheet, scale: Scale | None, title: TitleBlock) -> Plate:
    """Plate ``abdel-messih-map-net``: the map net at the paper's scale 1 : h/(n·c).

    N and the axes; H from the side view; the rays θ through H — each drafted from its image ray
    θ′ of ``image_rays`` and read (:func:`constructions.abdel_messih.scratch.map_angles`),
    or given by ``rays`` (package docstring) —, labelled with θ, clipped to the footprint of the
    photograph frame (its corners mapped through the side view); the ellipse of each circle r′,
    placed from the axes drafted for it (one scratch construction per ellipse, steps i)–v),
    read with the scale and laid off here). With a distortion table the ellipses of r′ − K·Δr′
    are solid and those of r′ dashed, and a plot of Δr′(r′) stands beside the map.
    A radius whose map is not an ellipse is drawn as the arc of its conic inside the footprint,
    and a note says so.

    The sheet scale k of the map cm is the largest ISO scale at which the net fits beside the
    column (or the one ``--scale`` names as a terrain scale 1 : N·k).
    """
    c, h, n = float(values["c"]), float(values["h"]), float(values["n"])
    N = h / (n * c)
    net = map_net_data(values)
    table = net.table
    rays = NetRays(values)
    thetas = rays.map
    area = drawing_area(sheet)
    column = PLOT_COLUMN if sheet.width >= 400 else 0.0
    room = Rect(area.x, area.y, area.w - column, area.h)
    x0, x1, y0, y1 = net.extent()
    w_mm, h_mm = (x1 - x0) * 10.0, (y1 - y0) * 10.0  # map mm
    rw, rh = room.w - 2 * NET_MARGIN, room.h - 2 * NET_MARGIN
    if scale is None:
        k = largest_fitting(w_mm, h_mm, rw, rh).model_per_mm
    else:
        k = scale.model_per_mm / N
        if w_mm / k > rw + 1e-9 or h_mm / k > rh + 1e-9:
            fit = terrain_scale(N, largest_fitting(w_mm, h_mm, rw, rh).model_per_mm)
            raise UserError(
                f"--scale {scale.text}: the map net would be {w_mm / k:.0f} × {h_mm / k:.0f} mm, the room is "
                f"{rw:.0f} × {rh:.0f} mm; use --scale {fit.text} or smaller (terrain scale), or --scale auto"
            )
    mm = 10.0 / k  # sheet mm per map cm
    xN = room.x + room.w / 2 - (x0 + x1) / 2 * mm
    yN = room.y + room.h / 2 + (y0 + y1) / 2 * mm
    d = Drafter()
    drafted = draft_map_net(d, (xN, yN), mm, net, rays)
    tables: list[Table] = []
    notes = [
        *_map_notes(values, net, N, k, list(drafted.outside)),
        _rays_note(rays),
        *radii_note([float(r) for r in values["radii"]], len(thetas)),
        *crowded_note(drafted.crowded),
    ]
    col_x = area.right - column + 6.0
    notes_at = None
    if table is not None and column:
        distortion_plot(d, table, values["radii"], Rect(col_x + 14.0, area.y + 8.0, column - 30.0, PLOT_H))
        d.step(4, f"The radial distortion Δr′(r′) of the table {table.source} (data points and interpolant).")
    if column:
        y_tab = area.y + (PLOT_H + 30.0 if table is not None else 4.0)
        if len(net.ellipses) <= 12:
            tables.append(_ellipse_table(net, (col_x, y_tab), float(values.get("exaggerate", 1.0))))
            y_tab += 8.0 + 4.9 * (len(net.ellipses) + 1) + 10.0
        if len(thetas) <= 36:
            from drafting.render.scene import table_size

            tables.append(ray_table(rays, (col_x, y_tab)))
            y_tab += table_size(tables[-1])[1] + 10.0
        notes_at = (col_x, y_tab)
        notes = freetext.wrap(notes, area.right - col_x - 2.0)
    plate_scale = terrain_scale(N, k)
    return Plate(
        sheet=sheet,
        title_block=title,
        scale=plate_scale,
        steps=d.steps,
        views=(ViewInfo(MAP, (drafted.N.x, drafted.N.y), ("x:+x", "y:-y")),),
        tables=tuple(tables),
        notes=tuple(notes),
        notes_at=notes_at,
        scale_bar=default_scale_bar(sheet, plate_scale, unit="m"),
        label_height=NET_LABEL_H,
        name="abdel-messih-map-net",
        model_origin=(drafted.N.x, drafted.N.y),  # DXF in ground metres, N at the origin
    )


def _ellipse_table(net: MapNetData, at: tuple[float, float], k: float) -> Table:
    """r′, the radius the ellipse is built for, and its axes as read (map cm)."""
    corr = "r′ − Δr′" if k == 1.0 else f"r′ − {k:g}Δr′"
    rows: list[tuple[str, ...]] = [("r′", corr, "y_M", "a", "b")]
    for r, rc, e in net.ellipses:
        rows.append((f"{r:g}", f"{rc:.6f}", fmt(e["yM"]), fmt(e["a"]), fmt(e["b"])))
    return Table("Ellipse axes drafted and read (map cm)", tuple(rows), at=at, height=2.5, id="ellipses")


def _rays_note(rays: NetRays) -> str:
    """The map net's line on its rays."""
    if rays.given == "image":
        return (
            "Rays: θ at H from y, labelled as read; each drafted through the side view from its "
            f"image ray θ′ (given, {pencil_text(rays.image)})."
        )
    return f"Rays: θ at H from y, given ({pencil_text(rays.map)}); the image rays θ′ drafted from them."


def _map_notes(
    values: dict[str, Any], net: MapNetData, N: float, k: float, outside: list[float]
) -> list[str]:
    c, nu, n = values["c"], values["nu"], values["n"]
    given = f"(c = {c:g} cm, ν = {nu:g}°, n = {n:g})"
    paper = terrain_scale(N, 1.0).text
    lines = [
        f"Map scale {paper} = n·c/h {given};"
        if k == 1.0  # the one number the title block prints too
        else f"Map scale {terrain_scale(N, k).text}: n·c/h = {paper} {given}, drawn {k:g}× smaller;",
        f"map cm of the paper's second equations: 1 map cm = {10.0 / k:g} mm.",
        "Each ellipse placed from its axes, drafted by steps i)–v).",
    ]
    if net.table is not None:
        lines.append(f"Distortion: {net.table.source}. Dashed: r′; solid: r′ − Δr′.")
        lines.append("Plot: Δr′ in µm as tabulated; crosses: the table's rows, rings: the net's radii.")
    lines += exaggeration_note(values)
    horizon = float(c) / math.tan(math.radians(float(nu)))
    groups: dict[tuple[str, bool], list[float]] = {}
    for r, kind, runs in net.arcs:
        groups.setdefault((kind, bool(runs)), []).append(r)
    for (kind, drawn), rs in groups.items():
        where = "drawn as arcs inside the frame" if drawn else "outside the frame: not drawn"
        many = len(rs) > 1
        lines.append(
            f"r′ = {', '.join(f'{r:g}' for r in rs)} cm ≥ c·cot ν = {horizon:.4g} cm: "
            f"{'their maps are ' + kind + 's' if many else 'its map is a ' + kind}, "
            f"{where if many else where.replace('arcs', 'its arc')}."
        )
    lines += outside_note(outside)
    if net.cut is not None:
        lines.append(f"Frame cut at y′ = {net.cut:.2f} cm, short of the horizon y′ = c·cot ν.")
    return lines
