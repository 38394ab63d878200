"""The mission runner: missions on the bus clock, the vessel mode, safe mode and manual control.

    MissionRunner(bus, harbour, planners, vessels, link_action="continue")
        .create_crossing(vessel, undock, transit, dock) / .create_to_berth(vessel, berth_id)
        .create_waypoints(vessel, waypoints) -> Mission         (ValueError: a sentence on what is wrong)
        .start(id), .abort(id), .resume(id) -> Refusal | None
        .safe_mode(vessel, reason), .manual(vessel, surge, sway, yaw, hold_s), .rearm(vessel) -> Refusal | None
        .mission(id), .missions(), .current(vessel), .mode(vessel)
        .on_transition: [callback(mission)], .on_event: [callback(mission, MissionEvent)]   persistence hooks
        .monitors(vessel) -> VesselMonitors; .on_monitor: [callback(vessel, Condition)]   faults observed
        .operator_link(vessel, t_wall, operators)      the backend's count of operator consoles
        .close()

Bus: subscribes to nav, actuator state, lidar, wind, the vessel's AIS receiver, the world's unmapped
obstacles (for the metrics only) and the clock; at each 10 Hz tick t it steps the
vessel's running mission for instant t + 0.1 and publishes that Reference sample, which the DP node
(control.node) tracks at its next tick, so the two never race. It publishes the vessel mode
(`ferry/{vessel}/mode`: auto while a mission drives, idle after, safe in safe mode, when the node stops
DP and takes manual commands only), mission state (`ferry/{vessel}/mission`), events, and each
target's COLREGs situation while a transit's collision avoidance classifies traffic
(`ferry/{vessel}/situations`). Each lidar scan passes the vessel's perception (missions.perception),
whose points are the docking planner's obstacle points and go out on `ferry/{vessel}/lidar/obstacles`.

The vessel's monitors (missions.monitors) are fed from the same subscriptions, the actuator commands
the DP node sends and the GNSS receiver's fixes, and judged at each tick at the clock's instant;
each raise and rectify goes to `on_monitor` (the backend makes them alarms). A start is refused
while one is raised at severity alarm (the wind above the limit among them). A running mission answers
the raised ones as missions.responses says, at each tick: a minimum-risk stop, or a Hold that resumes
once none holds it; the operator link's, when its action is `hold`, holds on its loss and resumes on
an operator's `resume` only.

Traffic is what the vessel's AIS says (`ferry/{vessel}/sensors/ais`, or `.receive_ais` for a receiver
on the API), decoded (navigation.ais) and tracked (navigation.tracking, one tracker per vessel, run on
the tick): the tracks, never the simulator's ground truth, are the collision avoidance's targets,
and go out on `ferry/{vessel}/tracks`; a track unheard too long is dropped with an event. Reports
received at an instant are folded in at the next tick, so at 'max' a run does not depend on which
of the bus's threads delivered first.

Lockstep (time scale 'max'): while a mission runs the runner is a participant; before a tick it waits
for every planner job due by then (missions.planning), re-acking its last instant as a keep-alive,
and for the navigation and the lidar scan of its instant.
"""

from __future__ import annotations

import logging
import math
import threading
import uuid
from collections.abc import Callable
from dataclasses import dataclass, field, replace

import numpy as np
from shapely.geometry import MultiPolygon, Polygon

from bus import keys
from bus.heartbeat import Heartbeats
from bus.messages import (
    ActuatorCmd,
    ActuatorState,
    AisSentences,
    Clock,
    Event,
    GnssFix,
    LidarScan,
    ManualCommand,
    MissionState,
    Nav,
    Obstacles,
    PerceivedPoints,
    Situations,
    TargetSituation,
    TimeScale,
    Tracks,
    TrackState,
    VesselMode,
    VesselModeName,
    Wind,
)
from bus.session import Bus
from bus.ticks import EPS_S, Participant
from control.config import LOOP_PERIOD_S
from control.wire import to_reference
from maps.harbour import HarbourMap
from missions import config
from missions.legs import crossing_legs, hull_in_water, to_berth_poses, waypoint_legs
from missions.metrics import Metrics
from missions.mission import Mission, MissionEvent
from missions.monitors.board import VesselMonitors
from missions.monitors.condition import Condition
from missions.monitors.navigation import nav_lost_after_s
from missions.perception import Perception
from missions.phases import Context, Refusal
from missions.planning import Planners, PlanWorker
from missions.responses import LinkAction, Response, due, response
from navigation.ais import Decoded, decode
from navigation.tracking import Estimate, Tracker
from planners.colav import TargetTrack

log = logging.getLogger(__name__)

SOURCE = "missions"
TRACKING_SOURCE = "tracking"
NAV_WAIT_S = 1.0
"""Wall seconds a lockstep tick waits for its instant's navigation message before going on without."""


class UnknownVessel(LookupError):
    pass


@dataclass
class _Vessel:
    perception: Perception
    monitors: VesselMonitors = field(default_factory=VesselMonitors)
    nav: Nav | None = None
    actuators: ActuatorState | None = None
    mission: Mission | None = None
    safe: bool = False
    mode: VesselModeName = "idle"
    mode_sent_t: float = -math.inf
    heard_t: float = -math.inf  # the latest navigation message's time, valid or not
    scan_t: float = -math.inf  # the latest lidar scan's, once perceived
    perceived_sent_t: float = -math.inf
    situations: tuple = ()  # the colav situations last published
    tracker: Tracker = field(default_factory=Tracker)
    heard_ais: list[tuple[float, Decoded]] = field(default_factory=list)  # received, not yet folded in
    tracks: Tracks | None = None  # the tracks last published


def _heard(v: _Vessel, t: float) -> bool:
    """In lockstep the observer publishes the navigation of instant t from the sensors the simulator
    publishes before the clock, and the simulator the lidar just after it, on other subscribers'
    threads here: both of instant t are in (a lidar silent since before the last instant is not
    waited for)."""
    return v.heard_t >= t - EPS_S and (v.scan_t >= t - EPS_S or v.scan_t < t - LOOP_PERIOD_S - EPS_S)


class MissionRunner:
    def __init__(
        self,
        bus: Bus,
        harbour: HarbourMap,
        planners: Planners,
        vessels: list[str],
        link_action: LinkAction = "continue",
    ):
        self.bus, self.harbour, self.planners = bus, harbour, planners
        self.link_action: LinkAction = link_action
        self.worker = PlanWorker()
        self.on_transition: list[Callable[[Mission], None]] = []
        self.on_event: list[Callable[[Mission, MissionEvent], None]] = []
        self.on_monitor: list[Callable[[str, Condition], None]] = []
        self._vessels = {keys.check_vessel_id(v): _Vessel(Perception(harbour.land)) for v in vessels}
        self._missions: dict[str, Mission] = {}
        self._metrics: dict[str, Metrics] = {}
        self._lock = threading.RLock()
        self._now = 0.0
        self._wind_ne = np.zeros(2)
        self._time_scale: TimeScale = "max"  # the clock's, as last heard
        self._obstacles = MultiPolygon()  # the world's unmapped ones: ground truth, for the metrics only
        self._ais_lock = threading.Lock()
        self.lockstep = Participant(bus, config.PARTICIPANT, LOOP_PERIOD_S, NAV_WAIT_S)
        self._closed = False
        self._heartbeats = [Heartbeats(bus, v, "runner", lambda: {"t": self._now}) for v in self._vessels]
        for vessel in self._vessels:
            bus.subscribe_latest(keys.nav(vessel), Nav, self._on_nav)
            bus.subscribe(keys.actuators_state(vessel), ActuatorState, self._on_actuators)  # each: the monitors'
            bus.subscribe(keys.actuators_cmd(vessel), ActuatorCmd, self._on_command)
            bus.subscribe(keys.sensors_gnss(vessel), GnssFix, self._on_fix)
            bus.subscribe_latest(keys.lidar(vessel), LidarScan, self._on_lidar)
            bus.subscribe(keys.ais(vessel), AisSentences, self._on_ais)
        bus.subscribe(keys.WIND, Wind, self._on_wind)
        bus.subscribe(keys.OBSTACLES, Obstacles, self._on_obstacles)
        bus.subscribe_latest(keys.CLOCK, Clock, self._on_clock)

    # ---- missions

    def create_crossing(self, vessel: str, undock, transit, dock) -> Mission:
        for what, pose in [
            ("undock pose", undock),
            *((f"transit pose {k + 1}", p) for k, p in enumerate(transit)),
            ("dock pose", dock),
        ]:
            self._check_in_water(what, pose)
        return self._add(vessel, "crossing", crossing_legs(undock, transit, dock))

    def create_to_berth(self, vessel: str, berth_id: str) -> Mission:
        if berth_id not in self.harbour.berths:
            raise ValueError(
                f"There is no berth '{berth_id}' on map {self.harbour.id}; use one of {', '.join(self.harbour.berths)}."
            )
        nav = self._vessel(vessel).nav
        if nav is None:
            raise ValueError(
                f"No navigation from '{vessel}' yet, so its start berth is unknown; try again in a second."
            )
        undock, transit, dock = to_berth_poses(self.harbour, np.array([nav.north, nav.east, nav.psi]), berth_id)
        return self._add(vessel, "crossing", crossing_legs(undock, transit, dock))

    def create_waypoints(self, vessel: str, waypoints) -> Mission:
        if not waypoints:
            raise ValueError("A waypoint mission needs at least one waypoint.")
        for k, pose in enumerate(waypoints):
            self._check_in_water(f"waypoint {k + 1}", pose)
        return self._add(vessel, "waypoints", waypoint_legs(waypoints))

    def _check_in_water(self, what: str, pose) -> None:
        if not hull_in_water(self.harbour, pose):
            raise ValueError(f"The {what} puts the hull on land or outside the map; move it into open water.")

    def _add(self, vessel: str, kind, legs) -> Mission:
        self._vessel(vessel)
        with self._lock:
            ctx = Context(self.harbour, self.planners, self.worker, now=self._now)
            mission = Mission(uuid.uuid4().hex[:12], vessel, kind, legs, ctx)
            mission.listeners.append(self._on_mission_event)
            mission.machine.after_state_change.append(lambda _event, m=mission: self._on_mission_transition(m))
            self._missions[mission.id] = mission
            self._metrics[mission.id] = Metrics(self.harbour.land)
            v = self._vessels[vessel]
            if v.mission is None or not v.mission.running:  # a running mission stays the vessel's own
                v.mission = mission
            return mission

    def mission(self, mission_id: str) -> Mission | None:
        return self._missions.get(mission_id)

    def missions(self) -> list[Mission]:
        return list(self._missions.values())

    def metrics(self, mission_id: str) -> Metrics:
        return self._metrics[mission_id]

    def nav(self, vessel: str) -> Nav | None:
        return self._vessel(vessel).nav

    def current(self, vessel: str) -> Mission | None:
        """The vessel's latest mission (created or started), whatever its state; None if it has none."""
        v = self._vessels.get(vessel)
        return None if v is None else v.mission

    def mode(self, vessel: str) -> VesselModeName:
        """CONTRACT.md vessel mode; a vessel the runner does not drive is idle."""
        v = self._vessels.get(vessel)
        if v is None:
            return "idle"
        return "safe" if v.safe else "auto" if v.mission is not None and v.mission.running else "idle"

    # ---- commands (each a Refusal sentence or None)

    def start(self, mission_id: str) -> Refusal | None:
        with self._lock:
            mission = self._missions[mission_id]
            v = self._vessels[mission.vessel]
            if v.safe:
                return Refusal(f"Vessel '{mission.vessel}' is in safe mode; re-arm it before starting a mission.")
            if v.mission is not None and v.mission is not mission and v.mission.running:
                return Refusal(f"Vessel '{mission.vessel}' is running mission {v.mission.id}; abort it first.")
            self._check_monitors(mission.vessel, self._now)  # a wind heard since the last tick counts
            if (alarm := v.monitors.blocking()) is not None:
                return Refusal(
                    f"Vessel '{mission.vessel}' has an active {alarm.key} alarm: {alarm.text.rstrip('.')}; "
                    "start once it is rectified."
                )
            refusal = mission.start(self._now + LOOP_PERIOD_S, v.nav)
            if refusal is None:
                v.mission = mission
                self._publish_mode(mission.vessel, "auto", f"Mission {mission.id} started.")
                # In the lockstep from the next instant on, not from the first tick's ack: else the clock
                # runs on meanwhile and the first ticks act on the navigation of later instants.
                self.lockstep.ack(self._now)
            return refusal

    def abort(self, mission_id: str) -> Refusal | None:
        with self._lock:
            mission = self._missions[mission_id]
            refusal = mission.abort(self._now, "Aborted by the operator.", by_operator=True)
            if refusal is None and not self._vessels[mission.vessel].safe:
                self._publish_mode(mission.vessel, "idle", "Mission aborted by the operator.")
            return refusal

    def resume(self, mission_id: str) -> Refusal | None:
        """The operator ends a Hold (one held for the operator link only ends so); refused while a
        condition that holds it is still raised."""
        with self._lock:
            mission = self._missions[mission_id]
            if mission.held is not None and (holding := self._raised(mission.vessel, Response.HOLD)):
                return Refusal(
                    f"Mission {mission.id} is held by the {holding[0].key} condition: "
                    f"{holding[0].text.rstrip('.')}; resume once it is rectified."
                )
            return mission.resume(self._now)

    def safe_mode(self, vessel: str, reason: str) -> None:
        """CONTRACT.md: from any state, at once: autonomy stops, the vessel takes manual commands."""
        with self._lock:
            v = self._vessel(vessel)
            v.safe = True
            self._publish_mode(vessel, "safe", reason)
            if v.mission is not None:
                v.mission.safe_mode(self._now, reason)

    def manual(
        self, vessel: str, surge: float, sway: float, yaw: float, hold_s: float = config.MANUAL_HOLD_S
    ) -> Refusal | None:
        with self._lock:
            if not self._vessel(vessel).safe:
                return Refusal(f"Vessel '{vessel}' is not in safe mode; manual commands are taken only in safe mode.")
            self.bus.publish(
                keys.manual(vessel), ManualCommand(t=self._now, surge=surge, sway=sway, yaw=yaw, hold_s=hold_s)
            )
            return None

    def rearm(self, vessel: str) -> Refusal | None:
        """Leave safe mode: the mission is aborted and the vessel idles (DP holds where it is)."""
        with self._lock:
            v = self._vessel(vessel)
            if not v.safe:
                return Refusal(f"Vessel '{vessel}' is not in safe mode; there is nothing to re-arm.")
            v.safe = False
            if v.mission is not None:
                v.mission.rearm(self._now)
            self._publish_mode(vessel, "idle", "Re-armed from safe mode.")
            return None

    def vessel_side_lost(self, vessel: str, reason: str) -> None:
        """A vessel-side component is silent (backend.health, on wall time): the running mission
        fails now, with the reason, and the vessel is idle. Its clock may have stopped with it, so this
        does not wait for a tick; the vessel side stops or holds by itself (thruster command timeout,
        the DP node's hold), and a DP node that comes back holds where the vessel is."""
        with self._lock:
            v = self._vessel(vessel)
            mission = v.mission
            if mission is None or not mission.running:
                return
            mission.abort(self._now, f"{mission.state}: {reason.rstrip('.')}.")
            if not v.safe:
                self._publish_mode(vessel, "idle", f"Mission {mission.id} is {mission.state}.")

    @property
    def closed(self) -> bool:
        return self._closed

    def close(self) -> None:
        self._closed = True
        for heartbeats in self._heartbeats:
            heartbeats.close()
        self.lockstep.leave()
        self.worker.close()

    # ---- bus inputs

    def _vessel(self, vessel: str) -> _Vessel:
        if vessel not in self._vessels:
            raise UnknownVessel(f"Unknown vessel '{vessel}'; the runner drives {', '.join(self._vessels)}.")
        return self._vessels[vessel]

    def _on_nav(self, key: str, nav: Nav) -> None:
        v = self._vessels[keys.vessel_of(key)]
        v.monitors.nav(nav)
        if nav.valid:  # a receiver without a fix says so; its numbers are not navigation
            v.nav = nav
        with self.lockstep.arriving():
            v.heard_t = nav.t

    def _on_actuators(self, key: str, state: ActuatorState) -> None:
        v = self._vessels[keys.vessel_of(key)]
        v.actuators = state
        v.monitors.actuators(state)

    def _on_fix(self, key: str, fix: GnssFix) -> None:
        self._vessels[keys.vessel_of(key)].monitors.fix(fix)

    def _on_command(self, key: str, cmd: ActuatorCmd) -> None:
        self._vessels[keys.vessel_of(key)].monitors.command(cmd)

    def _on_lidar(self, key: str, scan: LidarScan) -> None:
        """Perceive each scan heard (persistence counts scans: in lockstep every one comes; faster than
        real time the simulator scans less often and a loaded machine skips some), and say what is
        perceived every PERCEIVED_PERIOD_S, for the console and the 3D view."""
        vessel = keys.vessel_of(key)
        v = self._vessels[vessel]
        v.monitors.scan(scan.t)
        points = v.perception.update(scan)
        if scan.t - v.perceived_sent_t >= config.PERCEIVED_PERIOD_S - EPS_S:
            v.perceived_sent_t = scan.t
            self.bus.publish(
                keys.obstacles(vessel), PerceivedPoints(t=scan.t, points=tuple(map(tuple, np.round(points, 3))))
            )
        with self.lockstep.arriving():
            v.scan_t = scan.t

    def _on_obstacles(self, _key: str, obstacles: Obstacles) -> None:
        self._obstacles = MultiPolygon([Polygon(o.polygon) for o in obstacles.obstacles])

    def _on_wind(self, _key: str, wind: Wind) -> None:
        # The mean wind, as air velocity (towards), for the transit planner's energy model.
        self._wind_ne = -wind.speed * np.array([math.cos(wind.from_angle), math.sin(wind.from_angle)])
        for v in self._vessels.values():
            v.monitors.wind(wind)

    def _on_ais(self, key: str, message: AisSentences) -> None:
        self.receive_ais(message.sentences, keys.vessel_of(key), message.t)

    def receive_ais(self, sentences, vessel: str | None = None, t: float | None = None) -> Decoded:
        """AIS sentences a vessel's receiver heard at t (default: now), or every vessel's when none
        is named (a shore receiver): decoded now, folded into the tracks at the next tick. Sentences
        that do not decode are counted and logged (navigation.ais) and reach no tracker."""
        targets = [self._vessel(vessel)] if vessel is not None else list(self._vessels.values())
        decoded = decode(sentences, self.harbour.origin)
        if decoded.positions or decoded.statics:
            with self._ais_lock:
                for v in targets:
                    v.heard_ais.append((self._now if t is None else t, decoded))
        return decoded

    def _targets(self, vessel: str, clock_t: float, now: float) -> tuple[TargetTrack, ...]:
        """The vessel's tracks at `now`, after folding in the reports received before this tick's
        clock instant `clock_t` and dropping the tracks unheard too long (each with an event)."""
        v = self._vessels[vessel]
        with self._ais_lock:
            due = sorted((h for h in v.heard_ais if h[0] < clock_t - EPS_S), key=lambda h: h[0])
            v.heard_ais = [h for h in v.heard_ais if h[0] >= clock_t - EPS_S]
        for t, decoded in due:
            v.tracker.update(t, decoded)
        for track in v.tracker.prune(now):
            self.bus.publish(
                keys.event(vessel),
                Event(
                    t=clock_t,
                    level="warning",
                    source=TRACKING_SOURCE,
                    message=f"AIS target {track.name or track.id} (MMSI {track.mmsi}) unheard for "
                    f"{v.tracker.cfg.timeout_s:g} s: its track is dropped.",
                ),
            )
        estimates = v.tracker.estimates(now)
        self._publish_tracks(vessel, now, estimates)
        return tuple(TargetTrack(e.id, e.north, e.east, e.course, e.speed, e.length, sigma=e.sigma) for e in estimates)

    def _publish_tracks(self, vessel: str, now: float, estimates: tuple[Estimate, ...]) -> None:
        v = self._vessels[vessel]
        if not estimates and (v.tracks is None or not v.tracks.tracks):
            return  # nothing tracked, and that said once
        v.tracks = Tracks(
            t=now,
            tracks=tuple(
                TrackState(
                    id=e.id,
                    mmsi=e.mmsi,
                    name=e.name,
                    north=e.north,
                    east=e.east,
                    course=e.course,
                    speed=e.speed,
                    length=e.length,
                    beam=e.beam,
                    sigma=e.sigma,
                    age=e.age,
                )
                for e in estimates
            ),
        )
        self.bus.publish(keys.tracks(vessel), v.tracks)

    def tracks(self, vessel: str) -> Tracks | None:
        """The vessel's AIS tracks as last published (each tick while there are any); None before any."""
        return self._vessel(vessel).tracks

    def _on_clock(self, _key: str, clock: Clock) -> None:
        if self.lockstep.due(clock.t) is None:
            return
        lockstep = clock.time_scale == "max"
        if lockstep and self.lockstep.acked_t is not None:
            # Every tick sees the navigation and the lidar scan of its own instant, and the plans due by the next.
            self.lockstep.wait_for(lambda: all(_heard(v, clock.t) for v in self._vessels.values()))
            self.worker.wait_due(clock.t + LOOP_PERIOD_S, keepalive=self.lockstep.keepalive)
        with self._lock:
            self._now = clock.t
            self._time_scale = clock.time_scale
            for vessel in self._vessels:
                self._check_monitors(vessel, clock.t)
                now = clock.t + LOOP_PERIOD_S
                self._tick(vessel, now, lockstep, self._targets(vessel, clock.t, now))
            running = any(v.mission is not None and v.mission.running for v in self._vessels.values())
        if running:
            self.lockstep.ack(clock.t)
        else:
            self.lockstep.leave()

    # ---- the tick

    def _tick(self, vessel: str, now: float, lockstep: bool, traffic: tuple[TargetTrack, ...]) -> None:
        """Step the vessel's running mission for instant `now` (one period ahead of the clock),
        with the other vessels as tracked then."""
        v = self._vessels[vessel]
        mission = v.mission
        if mission is None or not mission.running:
            self._publish_situations(vessel, now, ())
            self._repeat_mode(vessel, now)
            return
        metrics = self._metrics[mission.id]
        if v.nav is not None:
            metrics.update(v.nav, v.actuators, self._obstacles)
        mission.ctx.lockstep, mission.ctx.wind_ne, mission.ctx.traffic = lockstep, self._wind_ne, traffic
        mission.ctx.obstacle_points = v.perception.points
        mission.ctx.nav_lost_after_s = nav_lost_after_s(self._time_scale)
        try:
            setpoint = mission.tick(now, v.nav)
        except Exception as error:  # a bug must not leave the vessel uncommanded: fail, and hold
            if self._closed:  # its planners shut down under it: the backend's stop, which the archive tells
                return
            log.exception("Mission %s failed in %s", mission.id, mission.state)
            mission.abort(now, f"{mission.state}: internal error ({type(error).__name__}: {error}).")
            setpoint = None
        if not mission.running:
            self._publish_mode(vessel, "safe" if v.safe else "idle", f"Mission {mission.id} is {mission.state}.")
        elif setpoint is not None:
            reference = to_reference(now, setpoint)
            self.bus.publish(keys.reference(vessel), reference)
            v.monitors.reference(now, reference.north, reference.east)
        self._publish_situations(vessel, now, mission.situations if mission.running else ())
        self._repeat_mode(vessel, now)

    def monitors(self, vessel: str) -> VesselMonitors:
        """The vessel's monitors: `.active()` says which are raised now."""
        return self._vessel(vessel).monitors

    def operator_link(self, vessel: str, t_wall: float, operators: int) -> None:
        """The backend's count of the vessel's operator consoles at wall time t_wall (missions.monitors.link);
        a change is said at the bus time now, as every other monitor's."""
        with self._lock:
            changed = [replace(c, t=self._now) for c in self._vessel(vessel).monitors.check_link(t_wall, operators)]
            mission = self._vessels[vessel].mission
            for condition in changed:
                if condition.raised and response(condition.key, self.link_action) is Response.HOLD and mission:
                    mission.hold(self._now, condition.text, for_operator=True)
        self._said(vessel, changed)

    def _check_monitors(self, vessel: str, now: float) -> None:
        """Judge the vessel's monitors at the clock's instant `now`, whose observations are in."""
        v = self._vessels[vessel]
        mission = v.mission
        running = mission is not None and mission.running
        needs_lidar = running and mission is not None and mission.needs_lidar
        self._said(vessel, v.monitors.check(now, v.nav, self._time_scale, running, needs_lidar))
        if running:
            self._respond(vessel, now)

    def _raised(self, vessel: str, answer: Response, due_only: bool = False) -> list[Condition]:
        """The vessel's raised conditions that a running mission answers so, or only those to answer now
        (missions.responses.due); the link's aside: its Hold begins on its loss, not while it lasts."""
        return [
            c
            for c in self._vessels[vessel].monitors.active()
            if c.key != "link" and response(c.key, self.link_action) is answer and (not due_only or due(c, self._now))
        ]

    def _respond(self, vessel: str, now: float) -> None:
        """missions.responses at the clock's instant: stop on a pod that does not answer, else hold
        while a condition holds, and resume once none does (a Hold for the operator waits for them)."""
        mission = self._vessels[vessel].mission
        assert mission is not None  # running
        if stops := self._raised(vessel, Response.STOP, due_only=True):
            mission.stop(now, stops[0].text)
        elif holds := self._raised(vessel, Response.HOLD, due_only=True):
            mission.hold(now, holds[0].text)
        elif mission.held is not None and not mission.held.for_operator and not self._raised(vessel, Response.HOLD):
            mission.resume(now)

    def _said(self, vessel: str, changed: list[Condition]) -> None:
        for condition in changed:
            for callback in self.on_monitor:
                callback(vessel, condition)

    def _publish_mode(self, vessel: str, mode: VesselModeName, reason: str) -> None:
        v = self._vessels[vessel]
        v.mode, v.mode_sent_t = mode, self._now
        self.bus.publish(keys.mode(vessel), VesselMode(t=self._now, mode=mode, reason=reason))

    def _publish_situations(self, vessel: str, now: float, situations: tuple) -> None:
        """Each classification once (the colav hands back the same tuple until it classifies again),
        and once the empty list when there are none any more, so the console clears its labels."""
        v = self._vessels[vessel]
        if situations is v.situations or (not situations and not v.situations):
            return
        v.situations = situations
        self.bus.publish(
            keys.situations(vessel),
            Situations(
                t=now,
                targets=tuple(
                    TargetSituation(
                        id=s.id,
                        situation=s.situation.value,
                        t_cpa=s.encounter.t_cpa,
                        d_cpa=s.encounter.d_cpa,
                        t_crit=s.encounter.t_crit if math.isfinite(s.encounter.t_crit) else None,
                        distance=s.distance,
                    )
                    for s in situations
                ),
            ),
        )

    def _repeat_mode(self, vessel: str, now: float) -> None:
        """Say the mode now and then, so a DP node that (re)starts learns it (STATE_PUBLISH_PERIOD_S); the
        first time at the first tick, or a DP node started before the runner would hold in `auto`
        warning that no reference comes, where the vessel is idle."""
        v = self._vessels[vessel]
        if now - v.mode_sent_t >= config.STATE_PUBLISH_PERIOD_S:
            self._publish_mode(vessel, v.mode, "")

    # ---- mission outputs

    def _on_mission_transition(self, mission: Mission) -> None:
        self.bus.publish(
            keys.mission(mission.vessel),
            MissionState(
                t=mission.ctx.now,
                id=mission.id,
                kind=mission.kind,
                state=mission.state,
                active_states=tuple(mission.active_states),
                error=mission.error,
            ),
        )
        for callback in self.on_transition:
            callback(mission)

    def _on_mission_event(self, mission: Mission, event: MissionEvent) -> None:
        self.bus.publish(
            keys.event(mission.vessel), Event(t=event.t, level=event.level, source=SOURCE, message=event.message[:500])
        )
        for callback in self.on_event:
            callback(mission, event)
