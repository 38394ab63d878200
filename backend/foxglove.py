"""What a recording shows in Foxglove's Map, 3D and Log panels: Foxglove's own messages (JSON, with
the schemas Foxglove publishes, `backend/foxglove_schemas/`), made from the bus messages and the
missions a recorder hears, beside its raw channels (backend/recording.py).

    topic                          schema                   from
    foxglove/map                   foxglove.GeoJSON         the harbour map as stored (WGS84), once a file
    foxglove/harbour               foxglove.SceneUpdate     land, water, berth names in frame `map`, once a file
    foxglove/{vessel}/location     foxglove.LocationFix     navigation, every LOCATION_PERIOD_S of bus time
    foxglove/{vessel}/tf           foxglove.FrameTransform  navigation: frame `map` -> frame `{vessel}`
    foxglove/{vessel}/hull         foxglove.SceneUpdate     the hull in frame `{vessel}`, with its first navigation
    foxglove/{vessel}/plan         foxglove.SceneUpdate     the trajectory a mission tracks
    foxglove/{vessel}/convex_set   foxglove.SceneUpdate     the convex set a docking plan keeps to
    foxglove/{vessel}/plan/map     foxglove.GeoJSON         the same two on the map (WGS84)
    foxglove/traffic               foxglove.SceneUpdate     target vessels (the simulator's ground truth)
    foxglove/log                   foxglove.Log             events and mission transitions, named vessel/source

Frame `map` is the harbour in ENU about the map's origin (x east, y north, z up: Foxglove's 3D
panel is z-up, as the viser view, whose geometry `backend/scene.py` this shares); each vessel's
frame is its body frame, x forward, y to port, z up. Latitude and longitude come from the map's origin
(`maps.geodesy`); a heading stays radians clockwise from north, as LocationFix has it. Each kind of
scene entity has a topic of its own, so a player that seeks shows every kind's latest.

A bus message type gets Foxglove messages by an entry in `Channels.from_bus`: a key that a branch
adds is recorded raw at once, and shown in Foxglove once its type has an entry there.
"""

from __future__ import annotations

import json
import math
from collections.abc import Callable
from dataclasses import dataclass
from functools import cache
from importlib import resources
from typing import Any

import numpy as np
from shapely.geometry import LineString

from backend.scene import (
    CONVEX_SET_COLOR,
    CONVEX_SET_EXTENT_M,
    HULL_COLOR,
    HULL_HEIGHT_M,
    LAND_COLOR,
    LAND_HEIGHT_M,
    PLAN_COLOR,
    TRAFFIC_COLOR,
    WATER_COLOR,
    enu,
    extruded,
    heading_quaternion,
    land_polygons,
)
from bus import keys
from bus.messages import Event, Message, MissionState, Nav, Traffic
from maps.geodesy import ned_to_wgs84
from maps.harbour import HarbourMap
from planners.convex_set import ConvexSet
from planners.types import Trajectory
from vessel.params import PARAMS

LOCATION_PERIOD_S = 1.0
"""Choice: bus seconds between location fixes, a GNSS receiver's usual rate: the Map panel needs no
more (at a 1.4 m/s cruise the vessel moves 1.4 m), and pymap3d's conversion of one point costs about
0.5 ms, the recorder's largest cost but the lidar's; the 3D panel's transform follows every
navigation message."""
PLAN_TOLERANCE_M = 0.05
"""Choice: a plan drawn within 5 cm of its own track (shapely's simplify), a few hundred points for a transit."""
PLAN_Z_M, CONVEX_SET_Z_M, BERTH_LABEL_Z_M = 0.2, 0.15, 3.0
"""Choice: heights above the water of the plan, the convex set's outline and berth names, m (as the viser view)."""
LINE_M, LABEL_PX = 0.3, 14.0
"""Choice: line thickness in the 3D panel, m; berth names, pixels."""
LOG_LEVELS = {"info": 2, "warning": 3, "error": 4}
"""Event levels as foxglove.LogLevel (INFO, WARNING, ERROR)."""
LINE_STRIP, LINE_LOOP = 0, 1  # foxglove.LineType
MATCHING_ID, ALL = 0, 1  # foxglove.SceneEntityDeletionType
MAP_FRAME = "map"
LOG_TOPIC = "foxglove/log"

Stamp = Callable[[float], dict]
"""Bus time (s) to a Foxglove time {sec, nsec} on the recording's clock (backend.recording)."""


@dataclass(frozen=True)
class Out:
    """One Foxglove message to write: its topic, schema name (foxglove.X) and body."""

    topic: str
    schema: str
    message: dict


@cache
def schema(name: str) -> bytes:
    """The JSON schema of foxglove.<name> as Foxglove publishes it, compact, for a schema record."""
    text = resources.files("backend").joinpath("foxglove_schemas", f"{name.removeprefix('foxglove.')}.json")
    return json.dumps(json.loads(text.read_text()), separators=(",", ":")).encode()


def encode(message: dict) -> bytes:
    return json.dumps(message, separators=(",", ":")).encode()


def time_of(seconds: float) -> dict:
    """A Foxglove time or duration from seconds (>= 0)."""
    ns = round(seconds * 1e9)
    return {"sec": ns // 1_000_000_000, "nsec": ns % 1_000_000_000}


def log(stamp: Stamp, t: float, level: int, name: str, text: str) -> Out:
    return Out(
        LOG_TOPIC,
        "foxglove.Log",
        {"timestamp": stamp(t), "level": level, "message": text, "name": name, "file": "", "line": 0},
    )


class Channels:
    """The Foxglove messages of one recording, made as its bus messages and missions arrive; start()
    again for each file (what a file has shown once, it shows again)."""

    def __init__(self, harbour: HarbourMap):
        self.harbour = harbour
        self._harbour = _harbour_primitives(harbour)  # ~100 kB of land triangles, made once
        self._located: dict[str, float] = {}  # vessel -> bus time of its last location fix
        self._shown: dict[tuple[str, str], object] = {}  # (vessel, plan | convex_set) -> the one shown
        self.from_bus: dict[type[Message], Callable[[str, Any, Stamp], list[Out]]] = {
            Nav: self._nav,
            Event: self._event,
            MissionState: self._mission_state,
            Traffic: self._traffic,
        }
        """What each bus message type shows (the call gets its key, the message and the stamp)."""

    def start(self, stamp: Stamp, t: float) -> list[Out]:
        """What a new file begins with, at bus time t: the map and the harbour."""
        self._located, self._shown = {}, {}
        harbour = _entity("harbour", MAP_FRAME, stamp(t), self._harbour)
        return [
            Out("foxglove/map", "foxglove.GeoJSON", {"geojson": json.dumps(self.harbour.source)}),
            Out("foxglove/harbour", "foxglove.SceneUpdate", {"deletions": [], "entities": [harbour]}),
        ]

    def mission(
        self, vessel: str, t: float, plan: Trajectory | None, convex: ConvexSet | None, stamp: Stamp
    ) -> list[Out]:
        """A mission's plan and convex set at bus time t, each when it is not the one shown already."""
        out: list[Out] = []
        if self._new(vessel, "plan", plan):
            out.append(_plan(vessel, plan, stamp(t)))
        if self._new(vessel, "convex_set", convex):
            out.append(_convex_set(vessel, convex, stamp(t)))
        if out:
            out.append(_plan_map(vessel, plan, convex, self.harbour))
        return out

    def _new(self, vessel: str, kind: str, value: object) -> bool:
        if self._shown.get((vessel, kind)) is value:  # None before anything was shown: nothing to delete
            return False
        self._shown[(vessel, kind)] = value
        return True

    # ---- from bus messages

    def _nav(self, key: str, nav: Nav, stamp: Stamp) -> list[Out]:
        if not nav.valid:
            return []
        vessel, timestamp = keys.vessel_of(key), stamp(nav.t)
        out = [] if vessel in self._located else [_hull(vessel, timestamp)]
        w, x, y, z = heading_quaternion(nav.psi)
        transform = {
            "timestamp": timestamp,
            "parent_frame_id": MAP_FRAME,
            "child_frame_id": vessel,
            "translation": {"x": nav.east, "y": nav.north, "z": 0.0},  # ENU
            "rotation": {"x": x, "y": y, "z": z, "w": w},
        }
        out.append(Out(f"foxglove/{vessel}/tf", "foxglove.FrameTransform", transform))
        last = self._located.get(vessel)
        if last is None or not 0.0 <= nav.t - last < LOCATION_PERIOD_S:
            self._located[vessel] = nav.t
            fix = _location(vessel, nav, timestamp, self.harbour)
            out.append(Out(f"foxglove/{vessel}/location", "foxglove.LocationFix", fix))
        return out

    def _event(self, key: str, event: Event, stamp: Stamp) -> list[Out]:
        return [log(stamp, event.t, LOG_LEVELS[event.level], f"{keys.vessel_of(key)}/{event.source}", event.message)]

    def _mission_state(self, key: str, state: MissionState, stamp: Stamp) -> list[Out]:
        text = f"Mission {state.id} ({state.kind}): {state.state}" + (f". {state.error}" if state.error else "")
        level = LOG_LEVELS["error" if state.state == "Failed" else "info"]
        return [log(stamp, state.t, level, f"{keys.vessel_of(key)}/mission", text)]

    def _traffic(self, _key: str, traffic: Traffic, stamp: Stamp) -> list[Out]:
        timestamp = stamp(traffic.t)
        targets = [
            _entity(
                f"target/{target.id}",
                MAP_FRAME,
                timestamp,
                {
                    "cubes": [
                        {
                            "pose": _pose(target.north, target.east, HULL_HEIGHT_M / 2, target.course),
                            "size": {"x": target.length, "y": target.beam, "z": HULL_HEIGHT_M},
                            "color": _color(TRAFFIC_COLOR),
                        }
                    ]
                },
            )
            for target in traffic.targets
        ]
        everything = {"timestamp": timestamp, "type": ALL, "id": ""}  # targets gone since are gone here too
        return [Out("foxglove/traffic", "foxglove.SceneUpdate", {"deletions": [everything], "entities": targets})]


# ---- message bodies


def _location(vessel: str, nav: Nav, timestamp: dict, harbour: HarbourMap) -> dict:
    lat, lon = ned_to_wgs84(nav.north, nav.east, harbour.origin)
    c, s = math.cos(nav.psi), math.sin(nav.psi)
    north_dot, east_dot = nav.u * c - nav.v * s, nav.u * s + nav.v * c  # thesis eq. 2.1, R(psi) nu
    return {
        "timestamp": timestamp,
        "frame_id": vessel,
        "latitude": float(lat),
        "longitude": float(lon),
        "altitude": 0.0,
        "position_covariance": [0.0] * 9,
        "position_covariance_type": 0,  # UNKNOWN
        "heading": nav.psi,
        "velocity": {"x": east_dot, "y": north_dot, "z": 0.0},  # ENU
    }


def _hull(vessel: str, timestamp: dict) -> Out:
    g = PARAMS.geometry
    hull = {
        "pose": _pose_enu(0.0, 0.0, HULL_HEIGHT_M / 2),
        "size": {"x": g.length, "y": g.beam, "z": HULL_HEIGHT_M},
        "color": _color(HULL_COLOR),
    }
    bow = {  # the hull is a box: an arrow on deck says which end is forward
        "pose": _pose_enu(-g.length / 4, 0.0, HULL_HEIGHT_M + 0.05),
        "shaft_length": g.length / 2,
        "shaft_diameter": 0.15,
        "head_length": g.length / 4,
        "head_diameter": 0.5,
        "color": _color(PLAN_COLOR),
    }
    entity = _entity("hull", vessel, timestamp, {"cubes": [hull], "arrows": [bow]}, frame_locked=True)
    return Out(f"foxglove/{vessel}/hull", "foxglove.SceneUpdate", {"deletions": [], "entities": [entity]})


def plan_topic(vessel: str) -> str:
    return f"foxglove/{vessel}/plan"


def points_of(plan_update: dict) -> list[tuple[float, float]]:
    """The (north, east) points of a plan's SceneUpdate as _plan writes it; none for a deletion."""
    lines = [line for entity in plan_update["entities"] for line in entity["lines"]]
    return [(p["y"], p["x"]) for line in lines for p in line["points"]]  # ENU to NED


def _plan(vessel: str, plan: Trajectory | None, timestamp: dict) -> Out:
    topic = plan_topic(vessel)
    if plan is None:
        return Out(topic, "foxglove.SceneUpdate", _deleted("plan", timestamp))
    line = _line(LINE_STRIP, _plan_points(plan), PLAN_Z_M, PLAN_COLOR)
    entity = _entity("plan", MAP_FRAME, timestamp, {"lines": [line]})
    return Out(topic, "foxglove.SceneUpdate", {"deletions": [], "entities": [entity]})


def _convex_set(vessel: str, convex: ConvexSet | None, timestamp: dict) -> Out:
    topic = f"foxglove/{vessel}/convex_set"
    if convex is None:
        return Out(topic, "foxglove.SceneUpdate", _deleted("convex_set", timestamp))
    line = _line(LINE_LOOP, convex.vertices(CONVEX_SET_EXTENT_M), CONVEX_SET_Z_M, CONVEX_SET_COLOR)
    entity = _entity("convex_set", MAP_FRAME, timestamp, {"lines": [line]})
    return Out(topic, "foxglove.SceneUpdate", {"deletions": [], "entities": [entity]})


def _plan_map(vessel: str, plan: Trajectory | None, convex: ConvexSet | None, harbour: HarbourMap) -> Out:
    def lonlat(ne: np.ndarray) -> list[list[float]]:
        lat, lon = ned_to_wgs84(ne[:, 0], ne[:, 1], harbour.origin)
        return np.column_stack([lon, lat]).tolist()

    features = []
    if plan is not None:
        line = {"type": "LineString", "coordinates": lonlat(_plan_points(plan))}
        features.append({"type": "Feature", "geometry": line, "properties": {"name": f"{vessel} plan"}})
    if convex is not None:
        corners = convex.vertices(CONVEX_SET_EXTENT_M)
        ring = {"type": "Polygon", "coordinates": [lonlat(np.vstack([corners, corners[:1]]))]}
        features.append({"type": "Feature", "geometry": ring, "properties": {"name": f"{vessel} convex set"}})
    geojson = {"type": "FeatureCollection", "features": features}
    return Out(f"foxglove/{vessel}/plan/map", "foxglove.GeoJSON", {"geojson": json.dumps(geojson)})


def _plan_points(plan: Trajectory) -> np.ndarray:
    ne = plan.eta[:, :2]
    return np.asarray(LineString(ne).simplify(PLAN_TOLERANCE_M).coords) if len(ne) > 1 else ne


def _harbour_primitives(harbour: HarbourMap) -> dict[str, list]:
    """The harbour entity's primitives: the water, the land extruded, the berths' names."""
    n0, e0, n1, e1 = harbour.boundary.bounds
    water = {
        "pose": _pose_enu((e0 + e1) / 2, (n0 + n1) / 2, -0.05),
        "size": {"x": e1 - e0, "y": n1 - n0, "z": 0.05},
        "color": _color(WATER_COLOR),
    }
    land = []
    for polygon in land_polygons(harbour):
        vertices, faces = extruded(polygon, LAND_HEIGHT_M)
        land.append(
            {
                "pose": _pose_enu(0.0, 0.0, 0.0),
                "points": [{"x": x, "y": y, "z": z} for x, y, z in vertices.tolist()],
                "color": _color(LAND_COLOR),
                "colors": [],
                "indices": faces.ravel().tolist(),
            }
        )
    names = [
        {
            "pose": _pose(berth.north, berth.east, BERTH_LABEL_Z_M, math.pi / 2),
            "billboard": True,
            "font_size": LABEL_PX,
            "scale_invariant": True,
            "color": _color((255, 255, 255)),
            "text": berth.name,
        }
        for berth in harbour.berths.values()
    ]
    return {"cubes": [water], "triangles": land, "texts": names}


# ---- pieces of the schemas


def _entity(id: str, frame_id: str, timestamp: dict, primitives: dict[str, list], frame_locked: bool = False) -> dict:
    """A SceneEntity that lasts until replaced, of these primitives (arrows, cubes, ...; the rest empty)."""
    kinds = ("arrows", "cubes", "spheres", "cylinders", "lines", "triangles", "texts", "models")
    return {
        "timestamp": timestamp,
        "frame_id": frame_id,
        "id": id,
        "lifetime": time_of(0.0),  # forever
        "frame_locked": frame_locked,
        "metadata": [],
        **{kind: primitives.get(kind, []) for kind in kinds},
    }


def _deleted(id: str, timestamp: dict) -> dict:
    return {"deletions": [{"timestamp": timestamp, "type": MATCHING_ID, "id": id}], "entities": []}


def _line(kind: int, ne: np.ndarray, z: float, color: tuple[int, int, int]) -> dict:
    return {
        "type": kind,
        "pose": _pose_enu(0.0, 0.0, 0.0),
        "thickness": LINE_M,
        "scale_invariant": False,
        "points": [{"x": x, "y": y, "z": z} for x, y, z in enu(ne, z).tolist()],
        "color": _color(color),
        "colors": [],
        "indices": [],
    }


def _pose(north: float, east: float, z: float, psi: float) -> dict:
    """A pose in frame `map` from NED position and heading."""
    w, x, y, qz = heading_quaternion(psi)
    return {"position": {"x": east, "y": north, "z": z}, "orientation": {"x": x, "y": y, "z": qz, "w": w}}


def _pose_enu(x: float, y: float, z: float) -> dict:
    return {"position": {"x": x, "y": y, "z": z}, "orientation": {"x": 0.0, "y": 0.0, "z": 0.0, "w": 1.0}}


def _color(rgb: tuple[int, int, int]) -> dict:
    r, g, b = rgb
    return {"r": r / 255, "g": g / 255, "b": b / 255, "a": 1.0}
