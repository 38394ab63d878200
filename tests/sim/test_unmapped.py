"""Unmapped obstacles in the simulated world: the lidar sees them, the world key tells the truth about
them, and a polygon that makes no obstacle is refused with a sentence and changes nothing."""

from __future__ import annotations

import math

import numpy as np
import pytest
from pydantic import ValidationError

from bus import keys
from bus.messages import AddObstacle, Obstacles, RemoveObstacle, SimRequest
from maps.loader import load_map
from sim.config import SimConfig
from sim.lidar import LidarConfig
from sim.plant import SimState
from sim.simulator import Simulator
from sim.unmapped import water_problem
from tests.utils.waiting import wait_for

V = "milliampere"
POSE = np.array([0.0, 0.0, 0.0])  # mid-basin in the box harbour (walls at +-50 m), bow north
PONTOON = ((10.0, -2.0), (10.0, 2.0), (14.0, 2.0), (14.0, -2.0))  # dead ahead, 10 m off the control origin


def request(sim: Simulator, message):
    return sim.submit(SimRequest(request=message))


@pytest.fixture
def sim(bus):
    box = load_map("box_harbour")
    return Simulator(
        {V: SimState(eta=POSE)},
        bus=bus,
        config=SimConfig(lidar=LidarConfig(range_noise_std=0.0)),
        time_scale="max",
        obstacles=box.land_edges,
    )


def ahead_m(sim: Simulator) -> float:
    """The range of the ray straight ahead."""
    points = np.array(sim.scan(V).points)
    bearing = np.arctan2(points[:, 1], points[:, 0])
    return float(np.hypot(*points[np.argmin(np.abs(bearing))]))


def test_the_lidar_sees_an_obstacle_and_stops_seeing_it_once_removed(sim):
    assert ahead_m(sim) == pytest.approx(50.0, abs=0.01)  # the basin's wall
    reply = request(sim, AddObstacle(id="pontoon", polygon=PONTOON))
    assert reply.ok and reply.obstacles is not None and [o.id for o in reply.obstacles.obstacles] == ["pontoon"]
    assert ahead_m(sim) == pytest.approx(10.0, abs=1e-6)
    assert request(sim, RemoveObstacle(id="pontoon")).ok
    assert ahead_m(sim) == pytest.approx(50.0, abs=0.01)


def test_obstacles_without_an_id_are_named_and_the_world_key_tells_of_each(sim, bus):
    heard: list[Obstacles] = []
    bus.subscribe(keys.OBSTACLES, Obstacles, lambda _k, m: heard.append(m))
    assert request(sim, AddObstacle(id="obstacle-1", polygon=PONTOON)).ok
    shifted = tuple((n, e + 10.0) for n, e in PONTOON)
    reply = request(sim, AddObstacle(polygon=shifted))
    assert [o.id for o in reply.obstacles.obstacles] == ["obstacle-1", "obstacle-2"]  # the taken name is skipped
    wait_for(lambda: heard and len(heard[-1].obstacles) == 2, what="both obstacles on the world key")
    assert heard[-1].obstacles[1].polygon == shifted
    sim.run_for(1.0)  # repeated once a second, for a listener that joins later
    wait_for(lambda: len(heard) >= 3, what="the repeat")
    assert request(sim, RemoveObstacle(id="obstacle-1")).ok and request(sim, RemoveObstacle(id="obstacle-2")).ok
    wait_for(lambda: heard[-1].obstacles == (), what="the world told that none is left")


@pytest.mark.parametrize(
    "polygon, sentence",
    [
        (((10.0, 0.0), (12.0, 0.0)), None),  # refused by the message itself: fewer than 3 corners
        (
            ((10.0, -2.0), (14.0, 2.0), (14.0, -2.0), (10.0, 2.0)),
            "The obstacle polygon crosses itself; give its corners in order around it.",
        ),
        (
            ((10.0, 0.0), (12.0, 0.0), (14.0, 0.0)),
            "The obstacle polygon has no area; give at least 3 corners that are not in one line.",
        ),
        (
            ((-1.0, -1.0), (-1.0, 1.0), (1.0, 1.0), (1.0, -1.0)),
            f"The obstacle polygon overlaps vessel '{V}'; place it clear of the hull.",
        ),
    ],
)
def test_a_polygon_that_makes_no_obstacle_is_refused_and_changes_nothing(sim, polygon, sentence):
    if sentence is None:
        with pytest.raises(ValidationError):
            AddObstacle(polygon=polygon)
        return
    reply = request(sim, AddObstacle(polygon=polygon))
    assert not reply.ok and reply.error == sentence
    assert reply.obstacles is not None and reply.obstacles.obstacles == ()
    assert ahead_m(sim) == pytest.approx(50.0, abs=0.01)


def test_nan_corners_never_reach_the_simulator():
    with pytest.raises(ValidationError):
        AddObstacle(polygon=((math.nan, 0.0), (1.0, 0.0), (1.0, 1.0)))


def test_a_taken_id_and_an_unknown_one_are_refused(sim):
    assert request(sim, AddObstacle(id="pontoon", polygon=PONTOON)).ok
    reply = request(sim, AddObstacle(id="pontoon", polygon=tuple((n + 20.0, e) for n, e in PONTOON)))
    assert reply.error == "An obstacle named 'pontoon' is already in the world; choose another id."
    assert request(sim, RemoveObstacle(id="raft")).error == "No obstacle 'raft'; GET /api/v1/sim/obstacles lists them."
    assert [o.id for o in request(sim, RemoveObstacle(id="pontoon")).obstacles.obstacles] == []


def test_an_obstacle_on_land_or_off_the_map_is_refused():
    box = load_map("box_harbour")
    assert water_problem(PONTOON, box.water) is None
    sentence = "The obstacle polygon lies on land or outside the map; place it in the water."
    assert water_problem(((45.0, 0.0), (45.0, 4.0), (55.0, 4.0), (55.0, 0.0)), box.water) == sentence
