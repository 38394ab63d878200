"""A PNG of a transit plan with Pillow, to read at a glance: the harbour north up with axes in metres
and a scale bar; land, the zone within r_c of land and the map's edge, corridor regions, the planned
track with heading ticks, start and goal footprints; beside it the legend, the wind on a compass and
the plan's figures.

    draw_plan(problem, path, *, trajectory=None, corridor=(), notes=(), pixels=900)

`pixels` is the map's longer side; the scale follows from it.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from pathlib import Path

import numpy as np
import shapely
from PIL import Image, ImageDraw, ImageFont
from shapely.geometry import Polygon

from planners.transit.problem import TransitProblem
from planners.types import Trajectory
from vessel.footprint import footprint_ned

LAND, LAND_EDGE, CLEARANCE, WATER = (190, 170, 120), (120, 100, 60), (214, 224, 236), (250, 252, 255)
CORRIDOR, PLAN, HEADING = (140, 200, 140), (20, 60, 200), (200, 30, 30)
START, GOAL, WIND = (0, 140, 60), (0, 0, 0), (90, 90, 90)
INK, GRID, PAPER = (30, 30, 30), (205, 212, 222), (255, 255, 255)
LEFT, BOTTOM, TOP, PANEL, PAD = 70, 56, 40, 250, 12  # px: margins for the axes and title, the side panel
HEADING_TICKS, HEADING_TICK_M = 25, 12.0
FONT = "DejaVuSans.ttf"
"""Choice: DejaVu Sans where the system has it (Debian's fonts-dejavu), for the harbours' names
(Brattøra); else Pillow's own font, which has no ø."""
NICE_STEPS_M = (10, 20, 25, 50, 100, 200, 250, 500, 1000, 2000, 5000)


def draw_plan(
    problem: TransitProblem,
    path: str | Path,
    *,
    trajectory: Trajectory | None = None,
    corridor=(),
    notes: Sequence[str] = (),
    pixels: int = 900,
) -> None:
    """Write the PNG of a transit problem, its corridor regions (A, b) and planned trajectory, with
    `notes` (a line each) under the legend."""
    harbour, clearance_m = problem.harbour, problem.clearance_m
    assert clearance_m is not None  # TransitProblem.__post_init__ sets it
    n0, e0, n1, e1 = harbour.boundary.bounds
    scale = pixels / max(e1 - e0, n1 - n0)  # px per metre
    width, height = round((e1 - e0) * scale), round((n1 - n0) * scale)
    font, small, bold = _font(15), _font(13), _font(17)

    def px(points) -> list[tuple[float, float]]:
        points = np.atleast_2d(points)
        return [(LEFT + (e - e0) * scale, TOP + (n1 - n) * scale) for n, e in points]

    image = Image.new("RGB", (LEFT + width + PANEL, TOP + height + BOTTOM), PAPER)
    draw = ImageDraw.Draw(image)
    draw.rectangle((LEFT, TOP, LEFT + width, TOP + height), fill=CLEARANCE)
    for polygon in shapely.get_parts(harbour.water.buffer(-clearance_m)):
        draw.polygon(px(shapely.get_coordinates(polygon.exterior)), fill=WATER)
        for hole in polygon.interiors:
            draw.polygon(px(shapely.get_coordinates(hole)), fill=CLEARANCE)
    step = _step(scale)
    east_ticks = np.arange(math.ceil(e0 / step) * step, e1 + 1e-9, step)
    north_ticks = np.arange(math.ceil(n0 / step) * step, n1 + 1e-9, step)
    for e in east_ticks:  # the grid under the land: it shows on the water only
        draw.line(px([[n0, e], [n1, e]]), fill=GRID)
    for n in north_ticks:
        draw.line(px([[n, e0], [n, e1]]), fill=GRID)
    for polygon in shapely.get_parts(harbour.land.intersection(harbour.boundary)):
        draw.polygon(px(shapely.get_coordinates(polygon.exterior)), fill=LAND, outline=LAND_EDGE)
    for region in corridor:
        vertices = _polygon_of(region.A, region.b - clearance_m, harbour.boundary)
        if len(vertices) >= 3:
            draw.polygon(px(vertices), outline=CORRIDOR)
    if trajectory is not None:  # heading ticks under the track: they show where heading and course differ
        for eta in trajectory.eta[:: _tick_every(trajectory)]:
            tip = eta[:2] + HEADING_TICK_M * np.array([np.cos(eta[2]), np.sin(eta[2])])
            draw.line(px([eta[:2], tip]), fill=HEADING, width=2)
        draw.line(px(trajectory.eta[:, :2]), fill=PLAN, width=3)
    for pose, colour, name in ((problem.start, START, "start"), (problem.goal, GOAL, "goal")):
        ((x, y),) = px(pose[:2])
        draw.ellipse((x - 7, y - 7, x + 7, y + 7), outline=colour, width=3)
        draw.polygon(px(footprint_ned(*pose)), outline=colour, width=2)
        draw.text((x + 11, y + 11), name, font=font, fill=colour, anchor="lt")
    draw.rectangle((LEFT, TOP, LEFT + width, TOP + height), outline=INK)

    # ---- axes in metres, NED about the map's origin
    for e in east_ticks:
        x, y = px([n0, e])[0]
        draw.line((x, y, x, y + 6), fill=INK)
        draw.text((x, y + 9), f"{e:g}", font=small, fill=INK, anchor="mt")
    for n in north_ticks:
        x, y = px([n, e0])[0]
        draw.line((x - 6, y, x, y), fill=INK)
        draw.text((x - 9, y), f"{n:g}", font=small, fill=INK, anchor="rm")
    draw.text((LEFT + width / 2, TOP + height + 32), "east (m)", font=font, fill=INK, anchor="mt")
    _vertical_text(image, (16, TOP + height / 2), "north (m)", font)
    title = f"Transit plan, {harbour.name}: r_c = {clearance_m:g} m from land and the map's edge"
    draw.text((LEFT, TOP / 2), title, font=bold, fill=INK, anchor="lm")
    _scale_bar(draw, (LEFT + 14, TOP + height - 14), scale, width, small)

    # ---- the side panel: legend, wind, figures
    x, y = LEFT + width + 24, TOP
    draw.text((x, y), "Legend", font=bold, fill=INK)
    y += 30
    entries = [
        ("fill", LAND, "land"),
        ("fill", CLEARANCE, f"within r_c = {clearance_m:g} m"),
        ("fill", WATER, "free water"),
        ("outline", CORRIDOR, "corridor regions"),
        ("line", PLAN, "planned track"),
        ("line", HEADING, "heading" if trajectory is None else f"heading, every {_tick_s(trajectory):.0f} s"),
        ("hull", START, "start"),
        ("hull", GOAL, "goal"),
    ]
    for kind, colour, label in entries:
        box = (x, y + 2, x + 26, y + 16)
        if kind == "fill":
            draw.rectangle(box, fill=colour, outline=INK)
        elif kind == "outline":
            draw.rectangle(box, outline=colour, width=2)
        elif kind == "line":
            draw.line((x, y + 9, x + 26, y + 9), fill=colour, width=3)
        else:
            draw.ellipse((x + 6, y + 2, x + 20, y + 16), outline=colour, width=3)
        draw.text((x + 36, y + 9), label, font=small, fill=INK, anchor="lm")
        y += 24
    y += 24
    _wind(draw, (x + PANEL / 2 - 24, y + 72), problem.wind_ne, small)
    y += 200
    for line in notes:
        draw.text((x, y), line, font=small, fill=INK)
        y += 20
    image.save(path)


def _step(scale: float) -> float:
    """The grid step (m): the smallest nice one at least 80 px apart."""
    return next((s for s in NICE_STEPS_M if s * scale >= 80), NICE_STEPS_M[-1])


def _tick_every(trajectory: Trajectory) -> int:
    """Samples between heading ticks: about HEADING_TICKS along the plan."""
    return max(1, len(trajectory.eta) // HEADING_TICKS)


def _tick_s(trajectory: Trajectory) -> float:
    """Seconds between heading ticks."""
    k = _tick_every(trajectory)
    return float(trajectory.t[k] - trajectory.t[0]) if len(trajectory.t) > k else trajectory.duration_s


def _scale_bar(draw: ImageDraw.ImageDraw, corner: tuple[float, float], scale: float, width: int, font) -> None:
    """A bar of a nice length, at most a fifth of the map's width (px), in four black and white
    parts, on a white box at the map's bottom left corner."""
    length = max((s for s in NICE_STEPS_M if s * scale <= 0.2 * width), default=NICE_STEPS_M[0])
    x, y = corner
    bar = length * scale
    draw.rectangle((x - 10, y - 32, x + bar + 30, y + 8), fill=PAPER, outline=INK)
    for k in range(4):
        draw.rectangle(
            (x + k * bar / 4, y - 8, x + (k + 1) * bar / 4, y - 2), fill=INK if k % 2 == 0 else PAPER, outline=INK
        )
    draw.text((x, y - 12), "0", font=font, fill=INK, anchor="mb")
    draw.text((x + bar, y - 12), f"{length:g}", font=font, fill=INK, anchor="mb")
    draw.text((x + bar + 8, y - 5), "m", font=font, fill=INK, anchor="lm")


def _wind(draw: ImageDraw.ImageDraw, centre: tuple[float, float], wind_ne: tuple[float, float], font) -> None:
    """A compass (north up) with the wind as an arrow the way it blows, and its speed and origin."""
    cx, cy, r = *centre, 60.0
    draw.ellipse((cx - r, cy - r, cx + r, cy + r), outline=INK, width=2)
    for label, (dx, dy) in {"N": (0, -1), "E": (1, 0), "S": (0, 1), "W": (-1, 0)}.items():
        draw.text((cx + dx * (r + 12), cy + dy * (r + 12)), label, font=font, fill=INK, anchor="mm")
    speed = math.hypot(*wind_ne)
    if speed < 1e-9:
        draw.text((cx, cy), "no wind", font=font, fill=INK, anchor="mm")
        return
    to = np.array([wind_ne[1], -wind_ne[0]]) / speed  # image x right = east, y down = south
    tail, tip = np.array([cx, cy]) - 0.8 * r * to, np.array([cx, cy]) + 0.8 * r * to
    draw.line((*tail, *tip), fill=WIND, width=4)
    side = np.array([-to[1], to[0]])
    draw.polygon([tuple(tip + 6 * to), tuple(tip - 14 * to + 8 * side), tuple(tip - 14 * to - 8 * side)], fill=WIND)
    from_deg = math.degrees(math.atan2(-wind_ne[1], -wind_ne[0])) % 360
    draw.text((cx, cy + r + 40), f"wind {speed:.1f} m/s from {from_deg:.0f}°", font=font, fill=INK, anchor="mm")


def _vertical_text(image: Image.Image, centre: tuple[float, float], text: str, font) -> None:
    left, top, right, bottom = font.getbbox(text)
    label = Image.new("RGB", (right - left + 4, bottom - top + 4), PAPER)
    ImageDraw.Draw(label).text((2 - left, 2 - top), text, font=font, fill=INK)
    label = label.rotate(90, expand=True)
    image.paste(label, (round(centre[0] - label.width / 2), round(centre[1] - label.height / 2)))


def _font(size: int) -> ImageFont.FreeTypeFont | ImageFont.ImageFont:
    try:
        return ImageFont.truetype(FONT, size)
    except OSError:  # not installed
        return ImageFont.load_default(size=size)


def _polygon_of(A: np.ndarray, b: np.ndarray, bounds: Polygon) -> np.ndarray:
    """Corners of {p : A p <= b} within `bounds`: the bounds cut by each half-plane in turn."""
    region = bounds
    for normal, offset in zip(A, b, strict=True):
        on_line, along = normal * offset, np.array([-normal[1], normal[0]])
        far = 1e5
        region = region.intersection(
            Polygon(
                [
                    on_line + far * along,
                    on_line - far * along,
                    on_line - far * along - far * normal,
                    on_line + far * along - far * normal,
                ]
            )
        )
    return shapely.get_coordinates(shapely.get_exterior_ring(region)) if not region.is_empty else np.empty((0, 2))
