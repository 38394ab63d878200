"""A past mission for the console's replay, read from its recording (docs/recordings.md): where the
vessel was, the plan it tracked and the events, on the recording's time line (bus time, continuing
over a restart of the simulator's clock), with the mission's states and the alarms of that time as
the database keeps them (bus time).

    replay(path, mission, alarms) -> MissionReplay

The live vessel is not touched: this reads a finished file, and the console plays it on its own layer.
"""

from __future__ import annotations

import json
import math
from pathlib import Path

from mcap.reader import make_reader

from backend.alarms import Alarm
from backend.api.schemas import (
    MissionPublic,
    MissionReplay,
    ReplayEvent,
    ReplayPlan,
    ReplayTrack,
    heading_deg_from,
)
from backend.foxglove import plan_topic, points_of
from backend.views import alarm_public
from bus import keys

TRACK_PERIOD_S = 0.2
"""Choice: the replay's track keeps one navigation sample per 0.2 s of recording time (5 Hz, half
the navigation rate: a 216 s crossing is about 1100 poses, a pose every 0.4 m at 2 m/s)."""
ALARMS_LOOKED_AT = 1000
"""Choice: the newest alarms of the vessel a replay looks through for those of its mission's time."""


def replay(path: Path, mission: MissionPublic, alarms: list[Alarm]) -> MissionReplay:
    """The mission `mission` as its recording at `path` holds it; `alarms`: its vessel's, any time."""
    vessel = mission.vessel
    track = ReplayTrack(t=[], north=[], east=[], heading_deg=[], speed=[])
    plans: list[ReplayPlan] = []
    events: list[ReplayEvent] = []
    nav_key, event_key = keys.nav(vessel), keys.event(vessel)
    start_t = end_t = None
    with path.open("rb") as f:
        for _schema, channel, message in make_reader(f).iter_messages(
            topics=[nav_key, event_key, plan_topic(vessel)], log_time_order=True
        ):
            t, data = message.log_time / 1e9, json.loads(message.data)
            start_t = t if start_t is None else start_t
            end_t = t
            if channel.topic == nav_key:
                if data["valid"] and (not track.t or t - track.t[-1] >= TRACK_PERIOD_S):
                    track.t.append(t)
                    track.north.append(data["north"])
                    track.east.append(data["east"])
                    track.heading_deg.append(heading_deg_from(data["psi"]))
                    track.speed.append(math.hypot(data["u"], data["v"]))
            elif channel.topic == event_key:
                events.append(ReplayEvent(t=t, level=data["level"], source=data["source"], message=data["message"]))
            else:
                ne = points_of(data)
                plans.append(ReplayPlan(t=t, north=[p[0] for p in ne], east=[p[1] for p in ne]))
    start_t, end_t = start_t or 0.0, end_t or 0.0
    during = [alarm_public(a) for a in alarms if _overlaps(a, start_t, end_t)]
    return MissionReplay(
        mission_id=mission.id,
        vessel=vessel,
        kind=mission.kind,
        start_t=start_t,
        end_t=end_t,
        track=track,
        plans=plans,
        history=mission.history,
        events=events,
        alarms=sorted(during, key=lambda a: a.raised_t),
    )


def _overlaps(alarm: Alarm, start_t: float, end_t: float) -> bool:
    """The alarm was raised by end_t and not cleared before start_t."""
    return alarm.raised_t <= end_t and (alarm.cleared_t is None or alarm.cleared_t >= start_t)
