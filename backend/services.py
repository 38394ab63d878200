"""What the API talks to, opened once per server: the bus, the harbour map, the telemetry cache
and its WebSocket fan-out, the mission runner, the API's planner worker processes, the wall-time
watch over the vessel side, and the simulator's control channel. The vessel side itself (simulator,
DP node) runs in processes of its own (backend/run.py, docker-compose.yml): nothing here can stall
its control loop."""

from __future__ import annotations

import asyncio
import json
import logging
import math
import time
from dataclasses import dataclass, field

import numpy as np

from backend import alarm_sources, plan_jobs
from backend.alarms import Alarm, Alarms
from backend.api.messages import EventMessage
from backend.api.schemas import ComponentPublic, VesselHealth, VesselState
from backend.archive import MissionArchive
from backend.authority import CommandAuthority
from backend.broadcast import Broadcaster
from backend.core.config import HEALTH_PUBLISH_S, PLAN_MAX_WAITING, PLAN_WORKERS, SAFE_MODE_ACK_S, Settings
from backend.db import Database, database_url, now
from backend.health import WATCHED, HealthWatch
from backend.plan_pool import PlanPool
from backend.prebuild import Prebuild
from backend.telemetry import Telemetry
from backend.view3d import View3D
from backend.views import alarm_public, convex_set_public, mission_public, target_public, track_public, vessel_state
from bus import keys
from bus.messages import Event, SimReply, SimRequest
from bus.session import Bus, BusConfig
from maps.harbour import HarbourMap
from maps.loader import load_map
from missions.planning import default_planners
from missions.runner import MissionRunner
from vessel.angles import wrap_angle

log = logging.getLogger(__name__)

SIM_REQUEST_TIMEOUT_S = 2.0
RESET_HEARD_S = 2.0
"""Choice: how long a reset waits for the vessel's new pose to reach the backend (milliseconds on one machine)."""
RESET_HEARD_M, RESET_HEARD_RAD = 1.0, math.radians(5.0)
"""Choice: navigation this near a reset pose is the vessel there (its noise is centimetres)."""


class SimUnavailable(RuntimeError):
    pass


class VesselSideUnavailable(RuntimeError):
    """The vessel side did not do or confirm what was asked; the message is the API's sentence."""


@dataclass
class Services:
    settings: Settings
    bus: Bus
    harbour: HarbourMap
    telemetry: Telemetry
    broadcaster: Broadcaster
    db: Database
    plans: PlanPool = field(default_factory=lambda: PlanPool(PLAN_WORKERS, PLAN_MAX_WAITING, (plan_jobs.__name__,)))
    """The API's plans (`POST /plans/...`), in worker processes started on the first one (or by the prebuild)."""
    prebuild: Prebuild | None = None
    """The solvers built ahead (settings.prebuild_planners), for the runner and the API; None: off."""
    view3d: View3D | None = None
    health: HealthWatch = field(init=False)  # open() makes it, from the bus
    """Which vessel-side components are alive, and whether navigation is current, on wall time."""
    _health_timer: asyncio.TimerHandle | None = None
    runner: MissionRunner = field(init=False)  # open() makes it, from the bus and the map
    """The mission runner (missions/): crossings, safe mode, manual control; vessel mode and mission."""
    archive: MissionArchive = field(init=False)  # open() makes it, from the runner
    """Missions kept in the database and recorded to MCAP, beyond the runner's memory."""
    alarms: Alarms = field(init=False)  # open() makes it, from the database
    """Alarms the operator acknowledges (backend/alarms.py), raised by backend.alarm_sources and the monitors."""
    authority: CommandAuthority = field(init=False)  # open() makes it, with the settings' lease
    """Who holds command authority of each vessel (backend/authority.py)."""
    states: dict[str, VesselState] = field(default_factory=dict)
    """The latest public state per vessel, made once per navigation message."""
    retained: dict[str, dict[str, str]] = field(default_factory=dict)
    """Per vessel, the last `plan` and `convex_set` message sent: a client that connects later gets
    them at once (they change every few seconds at most)."""
    _sent: dict[tuple[str, str], object] = field(default_factory=dict)
    """The plan and convex set last sent, per vessel and kind: each goes out once, when it is new."""

    @classmethod
    def open(cls, settings: Settings, bus_config: BusConfig | None = None) -> Services:
        """Open everything; call from within the server's event loop."""
        harbour = load_map(settings.map)
        bus = Bus(bus_config or BusConfig.from_env())
        db = Database(database_url(settings.data_dir, settings.database_url))
        services = cls(
            settings, bus, harbour, Telemetry(bus, settings.vessels), Broadcaster(asyncio.get_running_loop()), db
        )
        bus.subscribe_history(f"{keys.ROOT}/*/event", Event, services._persist)
        services.authority = CommandAuthority(settings.control_lease_s)
        services.alarms = Alarms(db, services._clock_t)
        services.alarms.listeners.append(services._send_alarm)
        services.runner = MissionRunner(
            bus, harbour, default_planners(harbour), settings.vessels, link_action=settings.link_action
        )
        services.archive = MissionArchive(db, bus, services.runner, settings.vessels, settings.data_dir)
        services.runner.on_transition.append(services._announce)
        services.health = HealthWatch(bus, settings.vessels, services._on_health, services._on_lost)
        alarm_sources.watch_health(services.alarms, services.health, settings.vessels)
        alarm_sources.watch_missions(services.alarms, services.runner, services.archive.interrupted)
        alarm_sources.watch_vessel_side(services.alarms, bus, db)
        alarm_sources.watch_monitors(services.alarms, services.runner)
        alarm_sources.watch_link(services.health, services.runner, services.broadcaster.operators, settings.vessels)
        services.telemetry.listeners.append(services._broadcast)
        if settings.prebuild_planners:
            services.prebuild = Prebuild(settings.map, services.plans)
        if settings.viser_port:
            services.view3d = View3D(harbour, settings.host, settings.viser_port)
            services.telemetry.listeners.append(services._draw)
        services._health_timer = asyncio.get_running_loop().call_later(HEALTH_PUBLISH_S, services._publish_health)
        return services

    # ---- the vessel side's health

    def _on_health(self, vessel: str, component: str, alive: bool, sentence: str) -> None:
        """A component died or came back: the operator hears it at once (event, WebSocket)."""
        level = "info" if alive else "error"
        self.bus.publish(
            keys.event(vessel), Event(t=self._clock_t(vessel), level=level, source="health", message=sentence)
        )
        self.broadcaster.publish(vessel, self._health_message(vessel))

    def _on_lost(self, vessel: str, _component: str, sentence: str) -> None:
        """A vessel-side component silent for good: the running mission cannot go on without it."""
        self.runner.vessel_side_lost(vessel, sentence)

    def _publish_health(self) -> None:
        for vessel in self.settings.vessels:
            self.broadcaster.publish(vessel, self._health_message(vessel))
        self._health_timer = asyncio.get_running_loop().call_later(HEALTH_PUBLISH_S, self._publish_health)

    def _health_message(self, vessel: str) -> str:
        health = self.vessel_health(vessel)
        return json.dumps({"type": "health", "t": self._clock_t(vessel), **health.model_dump(mode="json")})

    def _send_alarm(self, alarm: Alarm) -> None:
        self.broadcaster.publish(alarm.vessel, self.alarm_message(alarm))

    def pong_message(self, vessel: str, client_t: float) -> str:
        """The WebSocket's `pong` to a client's `ping`, at the vessel's bus time now."""
        return json.dumps({"type": "pong", "t": self._clock_t(vessel), "client_t": client_t})

    def alarm_message(self, alarm: Alarm) -> str:
        """The WebSocket's `alarm` message of it, at the vessel's bus time now."""
        return json.dumps(
            {"type": "alarm", "t": self._clock_t(alarm.vessel), **alarm_public(alarm).model_dump(mode="json")}
        )

    def _clock_t(self, vessel: str) -> float:
        nav = self.telemetry.vessels[vessel].nav if vessel in self.telemetry.vessels else None
        return nav.t if nav is not None else 0.0

    def components(self) -> dict[str, ComponentPublic]:
        """CONTRACT.md's `/health` components: each at its worst over the vessels."""
        alive = not self.runner.closed  # both live in this process, so heard just now while it serves
        worst = {
            "runner": ComponentPublic(alive=alive, age_s=0.0),
            "planners": ComponentPublic(alive=alive, age_s=0.0, detail=self._planners_detail()),
        }
        for name in WATCHED:
            healths = [self.health.component(v, name) for v in self.settings.vessels]
            ages = [h.age_s for h in healths if h.age_s is not None]
            worst[name] = ComponentPublic(
                alive=all(h.alive for h in healths),
                age_s=max(ages) if len(ages) == len(healths) else None,
                restarts=sum(h.restarts for h in healths),
                detail="; ".join(h.detail for h in healths if h.detail),
            )
        return worst

    @property
    def planners_ready(self) -> bool:
        """The solvers built ahead are built (always, with the prebuild off: plans build their own)."""
        return self.prebuild is None or self.prebuild.ready

    def _planners_detail(self) -> str:
        asked = f"{self.plans.asked} API plans asked"
        return asked if self.prebuild is None else f"{asked}; {self.prebuild.detail}"

    def vessel_health(self, vessel: str) -> VesselHealth:
        age = self.health.nav_age_s(vessel)
        return VesselHealth(
            vessel=vessel,
            nav_age_s=age,
            nav_stale=self.health.nav_stale(vessel),
            components={n: self._component(vessel, n) for n in WATCHED},
        )

    def _component(self, vessel: str, name: str) -> ComponentPublic:
        h = self.health.component(vessel, name)
        return ComponentPublic(alive=h.alive, age_s=h.age_s, restarts=h.restarts, detail=h.detail)

    def await_safe_mode(self, vessel: str, since: float) -> None:
        """Wait, bounded by SAFE_MODE_ACK_S of wall time, until the DP node says it obeys safe mode
        (its heartbeat, sent at once on a mode change); SimUnavailable's sentence if it does not."""
        deadline = time.monotonic() + SAFE_MODE_ACK_S
        while True:
            heartbeat = self.health.heartbeat(vessel, "control", since)
            if heartbeat is not None and heartbeat.vessel_mode == "safe":
                return
            if time.monotonic() > deadline:
                health = self.health.component(vessel, "control")
                heard = "never heard" if health.age_s is None else f"last heard {health.age_s:.1f} s ago"
                raise VesselSideUnavailable(
                    f"Safe mode is set, but the DP node of '{vessel}' has not confirmed it within "
                    f"{SAFE_MODE_ACK_S:g} s ({heard}); the thrusters stop on their own command timeout."
                )
            time.sleep(0.01)

    def require_control(self, vessel: str) -> None:
        """VesselSideUnavailable's sentence when the DP node is not heard: a command to it would go nowhere."""
        health = self.health.component(vessel, "control")
        if not health.alive:
            heard = "has never been heard" if health.age_s is None else f"was last heard {health.age_s:.1f} s ago"
            raise VesselSideUnavailable(
                f"The DP node of '{vessel}' {heard}, so a manual command would not reach the thrusters."
            )

    def _announce(self, mission) -> None:
        """A mission's document, and its plan and convex set when new, to the vessel's WebSocket
        clients; a convex set with no rows says that none is in use any more."""
        now, vessel = mission.ctx.now, mission.vessel
        document = mission_public(mission, self.runner)
        self.broadcaster.publish(vessel, json.dumps({"type": "mission", "t": now, **document.model_dump(mode="json")}))
        if mission.plan is not None and self._is_new(vessel, "plan", mission.plan):
            assert document.plan is not None  # made from mission.plan
            self._send_retained(vessel, "plan", {"t": now, **document.plan.model_dump(mode="json")})
            if self.view3d is not None:
                self.view3d.draw_plan(vessel, mission.plan.eta[:, :2])
        if self._is_new(vessel, "convex_set", mission.convex_set):
            self._send_retained(
                vessel, "convex_set", {"t": now, **convex_set_public(mission.convex_set).model_dump(mode="json")}
            )
            if self.view3d is not None:
                self.view3d.draw_convex_set(vessel, mission.convex_set)

    def _is_new(self, vessel: str, kind: str, value: object) -> bool:
        if self._sent.get((vessel, kind)) is value:
            return False
        self._sent[(vessel, kind)] = value
        return True

    def _send_retained(self, vessel: str, kind: str, body: dict) -> None:
        text = self.retained.setdefault(vessel, {})[kind] = json.dumps({"type": kind, **body})
        self.broadcaster.publish(vessel, text)

    def _broadcast(self, vessel: str | None, kind: str, message) -> None:
        """Each nav message makes the vessel's public state once, for every reader and client; once
        a second it also refreshes a running mission's document (its metrics move continuously)."""
        if kind == "nav":
            assert vessel is not None  # only traffic is the world's
            self.health.heard_nav(vessel, message.t)
            state = vessel_state(vessel, self.telemetry, self.harbour, self.runner)
            assert state is not None  # its nav was just heard
            self.states[vessel] = state
            payload = {"type": "state", **state.model_dump(mode="json")}
            mission = self.runner.current(vessel)
            if mission is not None and mission.running and round(message.t * 10) % 10 == 0:
                self._announce(mission)
        elif kind == "traffic":
            payload = {
                "type": "traffic",
                "t": message.t,
                "targets": [target_public(t).model_dump(mode="json") for t in message.targets],
            }
        elif kind == "tracks":
            payload = {
                "type": "tracks",
                "t": message.t,
                "tracks": [track_public(t).model_dump(mode="json") for t in message.tracks],
            }
        elif kind in ("lidar", "obstacles"):
            payload = {"type": kind, "t": message.t, "points": message.points}
        elif kind == "event":  # with the wall time it is heard at, as GET /events gives it
            payload = EventMessage(type="event", at=now(), **message.model_dump()).model_dump(mode="json")
        else:
            payload = {"type": kind, **message.model_dump(mode="json")}
        self.broadcaster.publish(vessel, json.dumps(payload))

    def _draw(self, vessel: str | None, kind: str, message) -> None:
        assert self.view3d is not None  # a listener only while there is a view
        if kind == "nav":
            assert vessel is not None
            self.view3d.draw_vessel(vessel, message.north, message.east, message.psi)
        elif kind == "traffic":
            self.view3d.draw_traffic(message.targets)
        elif kind == "lidar" and message.points:
            assert vessel is not None
            self.view3d.draw_lidar(vessel, np.array(message.points))
        elif kind == "obstacles":
            assert vessel is not None
            self.view3d.draw_obstacle_points(vessel, np.array(message.points))

    def _persist(self, key: str, event: Event) -> None:
        """Store each event once: a vessel-side one said while the backend was down arrives from its
        sender's cache when the backend is back, and may arrive again later (bus.events)."""
        self.db.record_event(vessel=keys.vessel_of(key), **event.model_dump())

    def sim_request(self, request) -> SimReply:
        """Send one control request to the simulator, wherever it runs."""
        try:
            return self.bus.request(
                keys.SIM_CONTROL, SimRequest(request=request), SimReply, timeout_s=SIM_REQUEST_TIMEOUT_S
            )
        except TimeoutError as error:
            raise SimUnavailable(
                f"The simulator did not answer within {SIM_REQUEST_TIMEOUT_S:g} s; is it running?"
            ) from error

    def await_pose(self, vessel: str, eta: np.ndarray) -> None:
        """Wait, bounded, until the public state and the mission runner both have `vessel` at pose `eta`:
        the simulator acknowledges a reset before its new navigation reaches them, and a mission
        created in between would start from the old pose."""

        def near(north: float, east: float, psi: float) -> bool:
            return (
                math.hypot(north - eta[0], east - eta[1]) <= RESET_HEARD_M
                and abs(wrap_angle(psi - eta[2])) <= RESET_HEARD_RAD
            )

        def heard() -> bool:
            state, nav = self.states.get(vessel), self.runner.nav(vessel)
            return (
                state is not None
                and nav is not None
                and near(state.pose.north, state.pose.east, math.radians(state.pose.heading_deg))
                and near(nav.north, nav.east, nav.psi)
            )

        deadline = time.monotonic() + RESET_HEARD_S
        while not heard():
            if time.monotonic() > deadline:
                raise SimUnavailable(
                    f"The simulator reset '{vessel}', but its new pose did not reach the backend "
                    f"within {RESET_HEARD_S:g} s; is the bus up?"
                )
            time.sleep(0.005)

    def close(self) -> None:
        if self._health_timer is not None:
            self._health_timer.cancel()
        self.health.close()
        # The archive first: a mission the runner's shutdown cuts short is kept as under way, so the
        # next start says it was interrupted, not an internal error of the shutdown itself.
        self.archive.close()
        self.runner.close()
        if self.prebuild is not None:
            self.prebuild.close()
        self.plans.close()
        if self.view3d is not None:
            self.view3d.close()
        self.bus.close()
        self.db.close()
