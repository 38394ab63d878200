"""The 3D supervision view draws the harbour and follows the vessel."""

from __future__ import annotations

import math

import httpx
import numpy as np
import pytest
from shapely.geometry import Polygon

from backend.scene import CONVEX_SET_EXTENT_M, enu, extruded, heading_quaternion
from backend.view3d import View3D
from maps.loader import load_map
from planners.convex_set import convex_set
from tests.api.conftest import OBSERVER, embedded
from tests.utils.network import free_port
from tests.utils.waiting import wait_for


def top_area(vertices: np.ndarray, faces: np.ndarray, height: float) -> float:
    top = [vertices[f] for f in faces if np.all(vertices[f][:, 2] == height)]
    return sum(0.5 * np.linalg.norm(np.cross(b - a, c - a)) for a, b, c in top)


def test_ned_is_drawn_east_north_up():
    np.testing.assert_allclose(enu(np.array([[10.0, 3.0]]), 1.0), [[3.0, 10.0, 1.0]])
    # heading east (90 deg) is no rotation from viser's +x axis; north is a quarter turn
    np.testing.assert_allclose(heading_quaternion(math.pi / 2), (1.0, 0.0, 0.0, 0.0), atol=1e-12)
    np.testing.assert_allclose(heading_quaternion(0.0), (math.cos(math.pi / 4), 0, 0, math.sin(math.pi / 4)))


def test_extrusion_covers_an_l_shaped_polygon_exactly():
    L = Polygon([(0, 0), (0, 10), (4, 10), (4, 4), (10, 4), (10, 0)])
    vertices, faces = extruded(L, 2.0)
    assert top_area(vertices, faces, 2.0) == pytest.approx(L.area)
    assert len(faces) == 4 + 2 * 6  # four triangles on top, two per wall


def test_view_serves_and_follows_the_vessel(tmp_path):
    port = free_port()
    with embedded(tmp_path, viser_port=port) as client:
        assert httpx.get(f"http://127.0.0.1:{port}/", timeout=5).status_code == 200
        view: View3D = client.app.state.services.view3d
        assert view.server.scene.get_handle_by_name("/harbour/land/0") is not None
        state = wait_for(
            lambda: (
                (
                    r := client.get(
                        "/api/v1/vessels/milliampere/state", headers={"Authorization": f"Bearer {OBSERVER}"}
                    )
                ).status_code
                == 200
                and r.json()
            ),
            what="the vessel's state",
        )
        hull = wait_for(lambda: view.server.scene.get_handle_by_name("/vessel/milliampere/hull"), what="the hull")
        pose = state["pose"]
        np.testing.assert_allclose(hull.position[:2], [pose["east"], pose["north"]], atol=0.5)


def test_brattora_land_is_extruded_without_holes():
    harbour = load_map("brattora")
    land = harbour.land.intersection(harbour.boundary)
    for polygon in getattr(land, "geoms", [land]):
        assert top_area(*extruded(polygon, 2.0), 2.0) == pytest.approx(polygon.area, rel=1e-9)


def test_the_convex_set_is_outlined_and_removed(tmp_path):
    """draw_convex_set: the docking set's outline on the water at its corners; None takes it away."""
    harbour = load_map("box_harbour")
    view = View3D(harbour, "127.0.0.1", free_port())
    try:
        seed = np.array(harbour.boundary.centroid.coords[0])
        convex = convex_set(seed, harbour.edges, k=8)
        view.draw_convex_set("v", convex)
        outline = view.server.scene.get_handle_by_name("/convex_set/v")
        corners = np.unique(np.round(enu(convex.vertices(CONVEX_SET_EXTENT_M), 0.15), 2), axis=0)
        drawn = np.unique(np.round(outline.points.reshape(-1, 3).astype(float), 2), axis=0)  # viser keeps float32
        assert len(corners) >= 3 and drawn.shape == corners.shape
        np.testing.assert_allclose(drawn, corners, atol=0.011)
        view.draw_convex_set("v", None)
        assert view.server.scene.get_handle_by_name("/convex_set/v") is None
    finally:
        view.close()


def test_perceived_obstacle_points_are_a_layer_of_their_own_beside_the_raw_scan():
    """draw_obstacle_points: the points the docking planner is handed, in their own colour, above the
    raw scan; none takes them away and leaves the scan."""
    view = View3D(load_map("box_harbour"), "127.0.0.1", free_port())
    try:
        view.draw_lidar("v", np.array([[10.0, 0.0], [10.0, 1.0], [20.0, 5.0]]))
        view.draw_obstacle_points("v", np.array([[10.0, 0.0], [10.0, 1.0]]))
        scan = view.server.scene.get_handle_by_name("/lidar/v")
        kept = view.server.scene.get_handle_by_name("/obstacles/v")
        assert len(scan.points) == 3 and len(kept.points) == 2
        assert tuple(kept.colors.reshape(-1, 3)[0]) != tuple(scan.colors.reshape(-1, 3)[0])
        assert kept.points[:, 2].min() > scan.points[:, 2].max()  # drawn above the scan
        view.draw_obstacle_points("v", np.empty((0, 2)))
        assert view.server.scene.get_handle_by_name("/obstacles/v") is None
        assert view.server.scene.get_handle_by_name("/lidar/v") is not None
    finally:
        view.close()
