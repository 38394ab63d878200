"""What a crossing does about each monitor's condition (issue 19 item 3); docs/fault-responses.md is
this table with its reasons.

    response(key, link_action) -> Response      for a monitor's condition key ('thrust/0', 'gnss', ...)
    due(condition, now) -> bool                  raised long enough to be answered (HOLD_AFTER_S)

    CONTINUE  the alarm only: the operator is told, the mission goes on
    HOLD      the crossing's Hold: the vessel holds station where it is, the interrupted phase is
              replanned from there and resumes once every condition that held it is rectified (or,
              held for the operator link, once an operator resumes it); Failed after HOLD_FAIL_S
    STOP      the minimum-risk stop: holding station is not to be trusted with a pod that does not
              answer, so the mission fails at once, the vessel idles (DP holds it with what answers)
              and the operator takes over with the alarm in front of them

A navigation condition is answered once it has lasted NAV_HOLD_AFTER_S (the observer coasts through
brief GNSS outages and jumps), every other at once; a Hold resumes only once none is raised at all.
Navigation silence is also the crossing's own watchdog, NavLost (missions.mission), which holds the
last known pose at once.
"""

from __future__ import annotations

import enum
from typing import Literal

from bus.ticks import EPS_S
from missions.config import NAV_HOLD_AFTER_S
from missions.monitors.condition import Condition

LinkAction = Literal["continue", "hold"]


class Response(enum.Enum):
    CONTINUE = "continue"
    HOLD = "hold"
    STOP = "stop"


RESPONSES: dict[str, Response] = {
    "navigation": Response.HOLD,  # a poor navigation solution: stop making way on it
    "gnss": Response.HOLD,  # a degraded or jumping fix: the pose the plan is tracked on is in doubt
    "tracking": Response.CONTINUE,  # a warning: it has raised falsely under load (30 m off a leg it sailed)
    "lidar": Response.HOLD,  # docking without its eyes: wait for the scans
    "wind": Response.HOLD,  # above the limit: no way made until it drops
    "azimuth": Response.STOP,  # a seized slewing gear: the allocation's force goes astray
    "thrust": Response.STOP,  # a pod lost or weak: the other cannot hold three degrees of freedom
}
"""By the monitor's kind, the key's part before any '/{pod}' (missions.monitors)."""

HOLD_AFTER_S = {"navigation": NAV_HOLD_AFTER_S}
"""Sim seconds a kind's condition is raised before it is answered; the others, at once."""


def response(key: str, link_action: LinkAction) -> Response:
    kind = _kind(key)
    if kind == "link":
        return Response.HOLD if link_action == "hold" else Response.CONTINUE
    return RESPONSES.get(kind, Response.CONTINUE)


def due(condition: Condition, now: float) -> bool:
    """Whether a raised condition (its t: when it was raised) has lasted long enough to be answered."""
    return now - condition.t >= HOLD_AFTER_S.get(_kind(condition.key), 0.0) - EPS_S


def _kind(key: str) -> str:
    return key.split("/", 1)[0]
