"""Which message type travels on which key: for tools that take the bus whole (recordings, replay)."""

from __future__ import annotations

from bus import keys
from bus.messages import (
    ActuatorCmd,
    ActuatorState,
    AisSentences,
    AlarmReport,
    Clock,
    ClockAck,
    Event,
    GnssFix,
    Heartbeat,
    ImuSample,
    LidarScan,
    ManualCommand,
    Message,
    MissionState,
    Nav,
    Obstacles,
    PerceivedPoints,
    Reference,
    Situations,
    Tracks,
    Traffic,
    VesselMode,
    Wind,
)

_VESSEL_LEAVES: dict[str, type[Message]] = {
    "nav": Nav,
    "sensors/gnss": GnssFix,
    "sensors/imu": ImuSample,
    "actuators/cmd": ActuatorCmd,
    "actuators/state": ActuatorState,
    "reference": Reference,
    "mission": MissionState,
    "event": Event,
    "alarms": AlarmReport,
    "lidar": LidarScan,
    "mode": VesselMode,
    "manual": ManualCommand,
    "situations": Situations,
    "lidar/obstacles": PerceivedPoints,
    "sensors/ais": AisSentences,
    "tracks": Tracks,
    **{f"heartbeat/{c}": Heartbeat for c in ("simulator", "observer", "control", "runner", "planners")},
}
_WORLD_KEYS: dict[str, type[Message]] = {
    keys.CLOCK: Clock,
    keys.CLOCK_ACK: ClockAck,
    keys.WIND: Wind,
    keys.TRAFFIC: Traffic,
    keys.OBSTACLES: Obstacles,
}


def register(leaf: str, message_type: type[Message]) -> None:
    """Declare the type on `ferry/{vessel}/{leaf}` (for a package that adds a key of its own)."""
    _VESSEL_LEAVES[leaf] = message_type


def message_type(key: str) -> type[Message] | None:
    """The message type on a concrete key, or None for a key nobody declared."""
    if key in _WORLD_KEYS:
        return _WORLD_KEYS[key]
    parts = key.split("/", 2)
    return _VESSEL_LEAVES.get(parts[2]) if len(parts) == 3 and parts[0] == keys.ROOT else None
