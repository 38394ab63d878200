"""The simulator as its own OS process, talking to this one over Zenoh on loopback."""

from __future__ import annotations

import numpy as np

from bus import keys
from bus.messages import ActuatorCmd, GnssFix, Heartbeat, LidarScan, SimReply, SimRequest, ThrusterCommand
from bus.session import Bus
from maps.loader import load_map
from tests.utils.network import loopback_endpoint, peer_config
from tests.utils.processes import component
from tests.utils.waiting import wait_for

V = "ferry2"
OTHER = "ferry3"


def test_simulator_process_takes_commands_and_publishes_its_sensors():
    """With ideal sensors (`--sensors ideal`), so that the GNSS says exactly where the vessel is."""
    endpoint = loopback_endpoint()
    env = {"FERRY_ZENOH_LISTEN": endpoint, "FERRY_ZENOH_CONNECT": ""}
    args = ("--vessel", V, "--time-scale", "20", "--heading-deg", "90", "--sensors", "ideal")
    with component("sim", *args, env=env) as process, Bus(peer_config(connect=endpoint)) as bus:
        navs: list[GnssFix] = []
        bus.subscribe(keys.sensors_gnss(V), GnssFix, lambda _k, fix: navs.append(fix))
        wait_for(lambda: navs, timeout_s=20, what="GNSS from the simulator process")
        assert abs(navs[0].psi - 1.5708) < 1e-3

        bus.put(keys.actuators_cmd(V), b'{"t": 0, "thrusters": "full ahead"}')  # dropped by the simulator
        ahead = ActuatorCmd(t=0.0, thrusters=(ThrusterCommand(force=250.0, azimuth=0.0),) * 2)

        def commanded_and_moving():  # a controller commands all the time: one command times out
            bus.publish(keys.actuators_cmd(V), ahead)
            return navs[-1] if navs[-1].east > 1.0 else None

        moving = wait_for(commanded_and_moving, timeout_s=20, what="the vessel to make way east")
        assert moving.east > 1.0 and abs(moving.north) < 0.1 * moving.east

        reply = bus.request(keys.SIM_CONTROL, SimRequest(request={"op": "clock"}), SimReply)
        assert reply.ok and reply.clock.time_scale == 20.0 and reply.vessels == (V,)
        assert process.poll() is None, "the simulator process must survive bad input"


def test_simulator_process_with_a_map_starts_at_its_first_berth_and_scans_its_coast():
    """What `make run` starts as a child: every vessel at the map's berth, the lidar on its land,
    FERRY_TIME_SCALE (with ideal sensors, so that the GNSS says exactly where)."""
    berth = next(iter(load_map("brattora").berths.values()))
    endpoint = loopback_endpoint()
    env = {"FERRY_ZENOH_LISTEN": endpoint, "FERRY_ZENOH_CONNECT": "", "FERRY_TIME_SCALE": "5"}
    with (
        component(
            "sim", "--vessel", V, "--vessel", OTHER, "--map", "brattora", "--sensors", "ideal", env=env
        ) as process,
        Bus(peer_config(connect=endpoint)) as bus,
    ):
        navs: list[GnssFix] = []
        scans: list[LidarScan] = []
        beats: list[Heartbeat] = []
        bus.subscribe(keys.sensors_gnss(V), GnssFix, lambda _k, fix: navs.append(fix))
        bus.subscribe(keys.lidar(V), LidarScan, lambda _k, scan: scans.append(scan))
        bus.subscribe(keys.heartbeat(V, "simulator"), Heartbeat, lambda _k, beat: beats.append(beat))
        others: list[GnssFix] = []
        bus.subscribe(keys.sensors_gnss(OTHER), GnssFix, lambda _k, fix: others.append(fix))
        wait_for(lambda: navs and scans and beats and others, timeout_s=20, what="GNSS, lidar and a heartbeat")
        for nav in (navs[0], others[0]):
            np.testing.assert_allclose([nav.north, nav.east, nav.psi], berth.eta, atol=1e-6)
        points = np.array(scans[0].points)
        assert len(points) > 100 and np.all(np.hypot(*(points - berth.eta[:2]).T) <= 100.0 + 0.2)
        assert beats[0].component == "simulator" and beats[0].t >= 0.0
        reply = bus.request(keys.SIM_CONTROL, SimRequest(request={"op": "clock"}), SimReply)
        assert reply.ok and reply.clock.time_scale == 5.0 and reply.vessels == (V, OTHER)
        assert process.poll() is None
