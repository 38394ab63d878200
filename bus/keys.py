"""Key expressions of the bus (CONTRACT.md). The vessel id is a path segment, so a fleet is more keys,
not more code; `ferry/*/nav` subscribes to every vessel's navigation."""

from __future__ import annotations

import re

ROOT = "ferry"
DEFAULT_VESSEL = "milliampere"
TRAFFIC = f"{ROOT}/world/traffic"
WIND = f"{ROOT}/world/wind"
OBSTACLES = f"{ROOT}/world/obstacles"
"""The world's unmapped obstacles, ground truth for mission metrics only (our addition to CONTRACT.md)."""
CLOCK = f"{ROOT}/sim/clock"
CLOCK_ACK = f"{ROOT}/sim/clock/ack"
SIM_CONTROL = f"{ROOT}/sim/control"
"""Queryable: time scale, wind and reset requests to the simulator (our addition to CONTRACT.md)."""

_VESSEL_ID = re.compile(r"^[A-Za-z0-9_-]{1,64}$")


def check_vessel_id(vessel: str) -> str:
    """A vessel id is one key segment: letters, digits, '_' or '-', at most 64 characters."""
    if not _VESSEL_ID.match(vessel):
        raise ValueError(f"Vessel id {vessel!r} must be 1-64 letters, digits, '_' or '-'.")
    return vessel


def _vessel_key(vessel: str, leaf: str) -> str:
    return f"{ROOT}/{check_vessel_id(vessel)}/{leaf}"


def nav(vessel: str) -> str:
    return _vessel_key(vessel, "nav")


def sensors_gnss(vessel: str) -> str:
    """Raw GNSS compass output (position, heading), as the receiver gives it."""
    return _vessel_key(vessel, "sensors/gnss")


def sensors_imu(vessel: str) -> str:
    """Raw inertial samples (specific force, yaw rate) in the body frame."""
    return _vessel_key(vessel, "sensors/imu")


def actuators_cmd(vessel: str) -> str:
    return _vessel_key(vessel, "actuators/cmd")


def actuators_state(vessel: str) -> str:
    return _vessel_key(vessel, "actuators/state")


def lidar(vessel: str) -> str:
    return _vessel_key(vessel, "lidar")


def obstacles(vessel: str) -> str:
    """The lidar points the vessel's perception keeps as unmapped obstacles: our addition to CONTRACT.md's keys."""
    return _vessel_key(vessel, "lidar/obstacles")


def ais(vessel: str) -> str:
    """The vessel's AIS receiver: raw NMEA sentences (issue 18, our addition to CONTRACT.md's keys)."""
    return _vessel_key(vessel, "sensors/ais")


def tracks(vessel: str) -> str:
    """The other vessels as this vessel tracks them from AIS: our addition to CONTRACT.md's keys."""
    return _vessel_key(vessel, "tracks")


def reference(vessel: str) -> str:
    return _vessel_key(vessel, "reference")


def mission(vessel: str) -> str:
    return _vessel_key(vessel, "mission")


def event(vessel: str) -> str:
    return _vessel_key(vessel, "event")


def alarms(vessel: str) -> str:
    """Vessel-side alarm conditions (bus.alarms): our addition to CONTRACT.md's keys."""
    return _vessel_key(vessel, "alarms")


def mode(vessel: str) -> str:
    """The vessel mode the DP node obeys (auto, idle, safe): our addition to CONTRACT.md's keys."""
    return _vessel_key(vessel, "mode")


def manual(vessel: str) -> str:
    """Dead-man manual force commands, acted on only in safe mode: our addition to CONTRACT.md's keys."""
    return _vessel_key(vessel, "manual")


def situations(vessel: str) -> str:
    """Each target's COLREGs situation as the vessel's collision avoidance reads it: our addition to
    CONTRACT.md's keys."""
    return _vessel_key(vessel, "situations")


def heartbeat(vessel: str, component: str) -> str:
    """A component's heartbeat (bus.heartbeat): our addition to CONTRACT.md's keys."""
    return _vessel_key(vessel, f"heartbeat/{component}")


def vessel_of(key: str) -> str:
    """The vessel id in a per-vessel key such as 'ferry/milliampere/nav'."""
    parts = key.split("/")
    if len(parts) < 3 or parts[0] != ROOT or parts[1] in ("world", "sim"):
        raise ValueError(f"Key {key!r} names no vessel.")
    return parts[1]
