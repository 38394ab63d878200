"""The 3D supervision view (viser, port 8080): the harbour's land extruded, the vessel, its plan,
the docking convex set, lidar points (raw, and those the perception keeps as obstacles) and traffic,
updated live from the bus.

viser's world is z-up; the scene is drawn in ENU (backend/scene.py, shared with the Foxglove channels
of recordings). Scene paths are named per concern (`/harbour/land`, `/vessel/{id}/hull`,
`/plan/{id}`), and every `draw_*` is idempotent: drawing again replaces.
"""

from __future__ import annotations

import logging

import numpy as np
import viser

from backend.scene import (
    CONVEX_SET_COLOR,
    CONVEX_SET_EXTENT_M,
    HULL_COLOR,
    HULL_HEIGHT_M,
    LAND_COLOR,
    LAND_HEIGHT_M,
    LIDAR_COLOR,
    OBSTACLE_POINTS_COLOR,
    PLAN_COLOR,
    TRAFFIC_COLOR,
    WATER_COLOR,
    enu,
    extruded,
    heading_quaternion,
    land_polygons,
)
from maps.harbour import HarbourMap
from vessel.params import PARAMS

log = logging.getLogger(__name__)


class View3D:
    def __init__(self, harbour: HarbourMap, host: str, port: int):
        self.server = viser.ViserServer(host=host, port=port, label=f"milliAmpere: {harbour.name}", verbose=False)
        self.harbour = harbour
        self._hulls: dict[str, viser.BoxHandle] = {}
        self._drawn: dict[str, dict[str, viser.SceneNodeHandle]] = {
            "plan": {},
            "convex_set": {},
            "lidar": {},
            "obstacles": {},
            "traffic": {},
        }
        # viser's default city environment washes flat harbour colours out to white; plain lights keep them.
        self.server.scene.configure_environment_map(None)
        self.server.scene.add_light_ambient("/light/ambient", intensity=0.6)
        self.server.scene.add_light_directional("/light/sun", intensity=2.0, wxyz=(0.92, 0.38, 0.0, 0.0))
        self._draw_harbour()
        with self.server.gui.add_folder("Layers"):
            self._layers = {
                name: self.server.gui.add_checkbox(name, initial_value=True)
                for name in ("plan", "convex_set", "lidar", "obstacles", "traffic")
            }
        for name, checkbox in self._layers.items():
            checkbox.on_update(lambda _event, name=name: self._set_visible(name))

    def _draw_harbour(self) -> None:
        water = self.harbour.boundary
        n0, e0, n1, e1 = water.bounds
        # Look down on the whole map from the south, high enough to see it all at once.
        centre = ((e0 + e1) / 2, (n0 + n1) / 2, 0.0)
        span = max(n1 - n0, e1 - e0)
        self.server.initial_camera.look_at = centre
        self.server.initial_camera.position = (centre[0], centre[1] - 0.6 * span, 0.7 * span)
        self.server.initial_camera.up = (0.0, 0.0, 1.0)
        self.server.scene.add_box(
            "/harbour/water",
            color=WATER_COLOR,
            dimensions=(e1 - e0, n1 - n0, 0.05),
            position=((e0 + e1) / 2, (n0 + n1) / 2, -0.05),
        )
        for k, polygon in enumerate(land_polygons(self.harbour)):
            vertices, faces = extruded(polygon, LAND_HEIGHT_M)
            self.server.scene.add_mesh_simple(
                f"/harbour/land/{k}", vertices, faces, color=LAND_COLOR, flat_shading=True, side="double"
            )
        for berth in self.harbour.berths.values():
            self.server.scene.add_label(
                f"/harbour/berths/{berth.id}",
                berth.name,
                position=tuple(enu(np.array([berth.north, berth.east]), 3.0)[0]),
            )

    def draw_vessel(self, vessel: str, north: float, east: float, psi: float) -> None:
        hull = self._hulls.get(vessel)
        if hull is None:
            g = PARAMS.geometry
            hull = self._hulls[vessel] = self.server.scene.add_box(
                f"/vessel/{vessel}/hull", color=HULL_COLOR, dimensions=(g.length, g.beam, HULL_HEIGHT_M)
            )
        hull.position = tuple(enu(np.array([north, east]), HULL_HEIGHT_M / 2)[0])
        hull.wxyz = heading_quaternion(psi)

    def draw_plan(self, vessel: str, ne: np.ndarray) -> None:
        """The planned track as a polyline just above the water."""
        points = enu(ne, 0.2)
        segments = np.stack([points[:-1], points[1:]], axis=1)
        self._drawn["plan"][vessel] = self.server.scene.add_line_segments(
            f"/plan/{vessel}", segments, PLAN_COLOR, thickness=0.4, visible=self._layers["plan"].value
        )

    def draw_convex_set(self, vessel: str, convex) -> None:
        """The docking plan's convex set (planners.convex_set.ConvexSet) as its outline on the water;
        None removes it."""
        drawn = self._drawn["convex_set"]
        if vessel in drawn:
            drawn.pop(vessel).remove()
        if convex is None:
            return
        points = enu(convex.vertices(CONVEX_SET_EXTENT_M), 0.15)
        segments = np.stack([points, np.roll(points, -1, axis=0)], axis=1)
        drawn[vessel] = self.server.scene.add_line_segments(
            f"/convex_set/{vessel}", segments, CONVEX_SET_COLOR, thickness=0.3, visible=self._layers["convex_set"].value
        )

    def draw_lidar(self, vessel: str, ne: np.ndarray) -> None:
        self._draw_points("lidar", vessel, ne, LIDAR_COLOR, 0.3, 0.5)

    def draw_obstacle_points(self, vessel: str, ne: np.ndarray) -> None:
        """The lidar points the docking planner is handed (missions.perception), larger, above the raw
        scan; none removes them."""
        self._draw_points("obstacles", vessel, ne, OBSTACLE_POINTS_COLOR, 0.5, 0.7)

    def _draw_points(self, layer: str, vessel: str, ne: np.ndarray, color, size: float, z: float) -> None:
        drawn = self._drawn[layer]
        if vessel in drawn and not len(ne):
            drawn.pop(vessel).remove()
        if len(ne):
            drawn[vessel] = self.server.scene.add_point_cloud(
                f"/{layer}/{vessel}",
                enu(ne, z).astype(np.float32),
                color,
                point_size=size,
                visible=self._layers[layer].value,
            )

    def draw_traffic(self, targets) -> None:
        """Target vessels as boxes; those gone since the last call are removed."""
        drawn = self._drawn["traffic"]
        for gone in set(drawn) - {t.id for t in targets}:
            drawn.pop(gone).remove()
        for t in targets:
            box = drawn.get(t.id)
            if box is None:
                box = drawn[t.id] = self.server.scene.add_box(
                    f"/traffic/{t.id}",
                    color=TRAFFIC_COLOR,
                    dimensions=(t.length, t.beam, HULL_HEIGHT_M),
                    visible=self._layers["traffic"].value,
                )
            box.position = tuple(enu(np.array([t.north, t.east]), HULL_HEIGHT_M / 2)[0])
            box.wxyz = heading_quaternion(t.course)

    def _set_visible(self, layer: str) -> None:
        for handle in self._drawn[layer].values():
            handle.visible = self._layers[layer].value

    def close(self) -> None:
        self.server.stop()
