"""The world as a vessel would present it: it listens for actuator commands and publishes raw
sensor messages (GNSS compass, IMU: sim.sensors; lidar), actuator state and the clock on the bus,
exactly as the real milliAmpere would; the faults injected (sim.faults) act on the sensors and on
what drives the thrusters. The navigation estimate is
not the simulator's: the vessel side's observer (navigation/) makes it from the sensors.

One thread owns all state: it paces the clock, answers control requests (time scale, wind, reset,
sensor levels, faults) between steps, applies the latest valid command per vessel (zero-order hold, as the thrusters
do) and integrates every vessel one fixed RK4 step. Other threads only hand it messages, so a run
is deterministic for a seed.

A command holds only for COMMAND_TIMEOUT_S (sim/config.py): past that with no new one, the
thrusters stop, as a real driver's would, and the simulator says so on the vessel's event key, and
again when commands come back. While it runs on a bus it sends each vessel's heartbeat.
"""

from __future__ import annotations

import itertools
import logging
import math
import queue
import threading
import time
from concurrent.futures import Future
from dataclasses import dataclass, replace
from functools import partial

import numpy as np

from bus import keys
from bus.events import EventLog
from bus.heartbeat import Heartbeats
from bus.messages import (
    ActuatorCmd,
    ActuatorState,
    AddFault,
    AddObstacle,
    AddTarget,
    AisSentences,
    Clock,
    ClockAck,
    EventLevel,
    GetClock,
    LidarScan,
    Nav,
    Obstacle,
    Obstacles,
    RemoveFault,
    RemoveObstacle,
    RemoveTarget,
    ResetVessel,
    SensorLevels,
    SetSensors,
    SetTimeScale,
    SetWind,
    SimReply,
    SimRequest,
    TargetState,
    ThrusterState,
    TimeScale,
    Traffic,
    Wind,
)
from bus.session import Bus
from bus.ticks import EPS_S, sim_seconds_at_least
from maps.geodesy import Origin
from sim import unmapped
from sim.ais import AisConfig, AisTransmitters
from sim.clock import Lockstep, Pacer
from sim.config import (
    COMMAND_LATENCY_S,
    COMMAND_TIMEOUT_S,
    COMMAND_TIMEOUT_TICKS,
    COMMAND_WAIT_S,
    LIDAR_MAX_WALL_RATE_HZ,
    MAX_TIME_SCALE,
    OBSTACLES_PERIOD_S,
    SensorSettings,
    SimConfig,
)
from sim.faults import FaultError, Faults
from sim.lidar import Lidar, LidarConfig
from sim.plant import Plant, SimState, ThrusterCmd
from sim.sensors import gnss, imu, truth
from sim.traffic import Target, advance, segments
from sim.wind import WindField, WindSettings
from vessel.footprint import footprint_ned

log = logging.getLogger(__name__)

REQUEST_TIMEOUT_S = 2.0
SOURCE = "simulator"
STOPPED = f"Thrusters stopped: no valid command for {COMMAND_TIMEOUT_S:g} s."
RESUMED = "Thrusters commanded again."
NO_COMMAND = ThrusterCmd()


def command_limits(time_scale: TimeScale, tick_s: float) -> tuple[float, float | None]:
    """How old a command may get, in sim and in wall seconds (None: not counted), at a time scale
    whose clock ticks every tick_s of sim time (sim/config.py, COMMAND_TIMEOUT_S and below)."""
    sim_limit_s = sim_seconds_at_least(COMMAND_TIMEOUT_S, COMMAND_LATENCY_S, time_scale)
    if time_scale == "max":
        return sim_limit_s, None
    return sim_limit_s, max(COMMAND_TIMEOUT_S, COMMAND_TIMEOUT_TICKS * tick_s / time_scale)


@dataclass(frozen=True)
class Received:
    """A valid command and when it arrived, on both clocks its age is counted on."""

    cmd: ThrusterCmd
    stamp: float
    """the instant the sender commanded (ActuatorCmd.t)"""
    t: float
    """sim time"""
    wall: float
    """time.monotonic()"""


@dataclass
class SimVessel:
    state: SimState
    received: Received | None = None
    """The last valid command; none at the start and after a reset: zero thrust, nothing to time out."""
    stopped: bool = False
    """The command timed out and the thrusters were stopped (and that said), until a command arrives."""
    sampled: SimState | None = None
    """The state at the last sensor output, where the IMU's next sample begins (None: none yet)."""
    sampled_t: float = 0.0
    restart: bool = True
    """The next GNSS output is the receiver's first in this world (at the start, after a reset)."""

    @property
    def cmd(self) -> ThrusterCmd:
        """The command the vessel holds (zero when none)."""
        return NO_COMMAND if self.received is None else self.received.cmd


class Simulator:
    def __init__(
        self,
        vessels: dict[str, SimState],
        bus: Bus | None = None,
        config: SimConfig = SimConfig(),
        wind: WindSettings = WindSettings(),
        time_scale: TimeScale = 1.0,
        obstacles: np.ndarray = np.empty((0, 2, 2)),  # noqa: B008 (size 0: nothing in it to change)
        origin: Origin | None = None,
    ):
        """`obstacles`: segments (N, 2, 2) [north, east] a lidar sees, the map's coast (HarbourMap.land_edges);
        obstacles the map lacks come and go by request (AddObstacle, RemoveObstacle: `unmapped`).
        `origin`: the map's NED origin (HarbourMap.origin), which AIS positions are sent about; without
        one no AIS is sent."""
        for vessel in vessels:
            keys.check_vessel_id(vessel)
        self.config = config
        self.bus = bus
        self.t = 0.0
        self.vessels = {vid: SimVessel(state) for vid, state in vessels.items()}
        self.pacer = Pacer(time_scale)
        self.lockstep = Lockstep()
        # Independent streams, so adding noise to navigation does not change the gusts.
        wind_rng, self._nav_rng, self._lidar_rng, ais_rng, self._fault_rng = (
            np.random.default_rng(s) for s in np.random.SeedSequence(config.seed).spawn(5)
        )
        self.sensors: SensorSettings = config.sensors
        """The sensor levels now (PUT /sim/sensors); replaced whole, so a reader on another thread
        sees one consistent set."""
        self.faults = Faults()
        self.obstacles = obstacles
        self.unmapped: dict[str, Obstacle] = {}
        self._unmapped_edges = unmapped.edges([])
        self._obstacles_heard = False  # so the world hears once that the last obstacle has gone
        self._obstacle_ids = itertools.count(1)  # names the ones added without an id
        self.lidar_levels: LidarConfig = config.lidar or LidarConfig()
        """The lidar's levels now (PUT /sim/sensors sets its rain), held even where no lidar scans."""
        self.lidar = Lidar(self.lidar_levels) if config.lidar is not None else None
        self.wind = WindField(wind, wind_rng)
        self.wind_ne = np.zeros(2)
        self.traffic: dict[str, Target] = {}
        self.ais_levels: AisConfig = config.ais or AisConfig()
        """The AIS levels now (PUT /sim/sensors), held even where no AIS is sent."""
        self.ais = (
            AisTransmitters(config.ais, origin, ais_rng) if config.ais is not None and origin is not None else None
        )
        self._traffic_heard = False  # so the world hears once that the last target has gone
        self._plant = Plant()
        self._steps = 0
        self._output_every = max(1, round(config.output_period_s / config.step_s))
        self._obstacles_every = max(1, round(OBSTACLES_PERIOD_S / config.step_s))
        self._scanned_t = -math.inf  # sim time of the last lidar scan
        self._requests: queue.SimpleQueue[tuple[SimRequest, Future]] = queue.SimpleQueue()
        self._thread: threading.Thread | None = None
        self._stop = threading.Event()
        self._commanded = threading.Condition()
        self._heartbeats: list[Heartbeats] = []
        self._events = {vid: EventLog(bus, vid, SOURCE) for vid in self.vessels} if bus is not None else {}
        if bus is not None:
            for vid in self.vessels:
                bus.subscribe(keys.actuators_cmd(vid), ActuatorCmd, self._on_command)
            bus.subscribe(keys.CLOCK_ACK, ClockAck, lambda _key, ack: self.lockstep.ack(ack))
            bus.serve(keys.SIM_CONTROL, SimRequest, self.submit, lambda sentence: SimReply(ok=False, error=sentence))

    # ---- inputs from other threads

    def _on_command(self, key: str, cmd: ActuatorCmd) -> None:
        # Aged from its arrival, not its stamp: a driver cannot trust the sender's clock.
        with self._commanded:
            self.vessels[keys.vessel_of(key)].received = Received(
                ThrusterCmd(
                    force=tuple(th.force for th in cmd.thrusters),  # pyright: ignore[reportArgumentType]  # ActuatorCmd has two
                    azimuth=tuple(th.azimuth for th in cmd.thrusters),  # pyright: ignore[reportArgumentType]
                ),
                stamp=cmd.t,
                t=self.t,
                wall=time.monotonic(),
            )
            self._commanded.notify_all()

    def submit(self, request: SimRequest) -> SimReply:
        """Carry out a control request between two steps and return its reply (thread-safe)."""
        if self._thread is None or threading.current_thread() is self._thread:
            return self._handle(request.request)
        future: Future = Future()
        self._requests.put((request, future))
        return future.result(timeout=REQUEST_TIMEOUT_S)

    # ---- the loop

    @property
    def running(self) -> bool:
        return self._thread is not None and self._thread.is_alive()

    def start(self) -> None:
        self._stop.clear()
        self._thread = threading.Thread(target=self._run, name="simulator", daemon=True)
        self._thread.start()
        if self.bus is not None:
            self._heartbeats = [
                Heartbeats(self.bus, vessel, SOURCE, partial(self._heartbeat, vessel)) for vessel in self.vessels
            ]

    def stop(self) -> None:
        self._stop.set()
        for heartbeat in self._heartbeats:
            heartbeat.close()
        self._heartbeats = []
        if self._thread is not None:
            self._thread.join(timeout=5.0)
        self._thread = None

    def _heartbeat(self, vessel: str) -> dict:
        return {"t": self.t, "detail": STOPPED if self.vessels[vessel].stopped else ""}

    def _run(self) -> None:
        while not self._stop.is_set():
            sleep_s = self.pacer.sleep_time(self.t)
            if sleep_s > 0.0:
                self._stop.wait(min(sleep_s, 0.05))
                self._service()
                continue
            self._service()
            self.step()

    def run_for(self, duration_s: float) -> None:
        """Advance `duration_s` of sim time in the caller's thread, as fast as possible (tests, bench)."""
        for _ in range(round(duration_s / self.config.step_s)):
            self.step()

    @property
    def output_due(self) -> bool:
        """The next step() publishes the outputs of instant t first."""
        return self._steps % self._output_every == 0

    def truth(self, vessel: str) -> Nav:
        """The vessel's true state now, as a navigation message (tests and benchmarks; no sensor gives it)."""
        return truth(self.t, self.vessels[vessel].state)

    def step(self) -> None:
        """Publish the outputs due at t, let lockstep participants act, then integrate to t + dt."""
        output = self.output_due
        if output:
            self._publish_outputs()
        if self.pacer.time_scale == "max" and self.bus is not None:
            self.lockstep.wait(self.t, self._service)
            if output and self.lockstep.participants:
                self._await_commands()
        dt = self.config.step_s
        self.wind_ne = self.wind.step(dt)
        for vid, vessel in self.vessels.items():
            vessel.state = self._plant.step(vessel.state, self._thrusters(vid, vessel), self.wind_ne, dt)
        self.traffic = {tid: advance(target, dt) for tid, target in self.traffic.items()}
        self._steps += 1
        self.t = self._steps * dt

    def _await_commands(self) -> None:
        """In lockstep, once the participants have acted on this instant: the command of each vessel
        whose controller commanded the instant before (so it streams, as the DP node does), for at
        most COMMAND_WAIT_S, so that it acts from its own instant whichever bus thread came first."""
        last_output = self.t - self.config.output_period_s - EPS_S
        deadline = time.monotonic() + COMMAND_WAIT_S

        def behind() -> bool:
            return any(
                (r := v.received) is not None and last_output <= r.stamp < self.t - EPS_S for v in self.vessels.values()
            )

        with self._commanded:
            while behind() and (left := deadline - time.monotonic()) > 0.0:
                self._commanded.wait(left)

    def _thrusters(self, vid: str, vessel: SimVessel) -> ThrusterCmd:
        """What the thrusters do this step: the held command, or no force once it has timed out, as the
        faults injected leave it (sim.faults)."""
        received = vessel.received  # once: the bus thread may replace it meanwhile
        if received is None:
            cmd = NO_COMMAND
        else:
            if self._timed_out(received) != vessel.stopped:
                vessel.stopped = not vessel.stopped
                self._say(vid, "warning" if vessel.stopped else "info", STOPPED if vessel.stopped else RESUMED)
            cmd = ThrusterCmd(azimuth=received.cmd.azimuth) if vessel.stopped else received.cmd
        for fault in self.faults.active(vid, self.t):
            cmd = fault.thrusters(cmd, vessel.state)
        return cmd

    def _timed_out(self, received: Received) -> bool:
        sim_limit_s, wall_limit_s = command_limits(self.pacer.time_scale, self.config.output_period_s)
        if self.t - received.t >= sim_limit_s - EPS_S:
            return True
        return wall_limit_s is not None and time.monotonic() - received.wall >= wall_limit_s

    def _say(self, vessel: str, level: EventLevel, message: str) -> None:
        log.log(logging.WARNING if level == "warning" else logging.INFO, "%s: %s", vessel, message)
        if self.bus is not None:
            self._events[vessel].publish(self.t, level, message)

    def _service(self) -> None:
        while True:
            try:
                request, future = self._requests.get_nowait()
            except queue.Empty:
                return
            future.set_result(self._handle(request.request))

    # ---- control requests (sim thread only)

    def _handle(self, request) -> SimReply:
        if isinstance(request, SetTimeScale):
            if request.scale != "max" and request.scale > MAX_TIME_SCALE:
                return self._reply(f"Time scale must be at most {MAX_TIME_SCALE:g}, or 'max'.")
            self.pacer.set_scale(request.scale)
        elif isinstance(request, SetWind):
            self.wind.settings = WindSettings(request.speed, request.from_angle, request.gust_std)
        elif isinstance(request, ResetVessel):
            vessel = self.vessels.get(request.vessel)
            if vessel is None:
                return self._reply(f"Unknown vessel {request.vessel!r}; known: {', '.join(self.vessels)}.")
            vessel.state = SimState(eta=np.array([request.north, request.east, request.psi]))
            vessel.received, vessel.restart = None, True
            vessel.sampled, vessel.sampled_t = vessel.state, self.t  # at rest here: the IMU's next sample starts now
            self._publish_gnss(request.vessel)  # now, not at the next output step: the backend awaits it
        elif isinstance(request, AddTarget):
            if request.id in self.traffic or request.id in self.vessels:
                return self._reply(f"A vessel named '{request.id}' is already in the world; choose another id.")
            target = Target(
                request.id,
                request.north,
                request.east,
                request.course,
                request.speed,
                request.length,
                request.waypoints,
                request.mmsi,
            )
            taken = next((t.id for t in self.traffic.values() if t.ais_mmsi == target.ais_mmsi), None)
            if taken is not None:
                return self._reply(f"Target '{taken}' already sends MMSI {target.ais_mmsi}; give this one an mmsi.")
            self.traffic[request.id] = target
        elif isinstance(request, RemoveTarget):
            if self.traffic.pop(request.id, None) is None:
                return self._reply(f"No target vessel '{request.id}'; GET /api/v1/sim/traffic lists them.")
        elif isinstance(request, SetSensors):
            self._set_sensors(request)
        elif isinstance(request, AddFault):
            if request.vessel not in self.vessels:
                return self._reply(f"Unknown vessel {request.vessel!r}; known: {', '.join(self.vessels)}.")
            try:
                injected = self.faults.add(
                    request.vessel, request.kind, request.params, request.start_t, request.duration_s, self.t
                )
            except FaultError as error:
                return self._reply(str(error))
            log.info("%s: fault %s (%s) from %.1f s", request.vessel, injected.id, request.kind, injected.start_t)
            return self._reply(fault_id=injected.id)
        elif isinstance(request, RemoveFault):
            if not self.faults.remove(request.id):
                return self._reply(f"No fault '{request.id}'; GET /api/v1/sim/faults lists them.")
        elif isinstance(request, AddObstacle):
            return self._add_obstacle(request)
        elif isinstance(request, RemoveObstacle):
            if self.unmapped.pop(request.id, None) is None:
                return self._reply(f"No obstacle '{request.id}'; GET /api/v1/sim/obstacles lists them.")
            self._obstacles_changed()
        else:
            assert isinstance(request, GetClock)
        return self._reply()

    def _add_obstacle(self, request: AddObstacle) -> SimReply:
        if request.id in self.unmapped:
            return self._reply(f"An obstacle named '{request.id}' is already in the world; choose another id.")
        hulls = {vid: footprint_ned(*v.state.eta) for vid, v in self.vessels.items()}
        problem = unmapped.shape_problem(request.polygon) or unmapped.hull_problem(request.polygon, hulls)
        if problem is not None:
            return self._reply(problem)
        oid = request.id or next(n for k in self._obstacle_ids if (n := f"obstacle-{k}") not in self.unmapped)
        self.unmapped[oid] = Obstacle(id=oid, polygon=request.polygon)
        self._obstacles_changed()
        return self._reply()

    def _obstacles_changed(self) -> None:
        self._unmapped_edges = unmapped.edges(o.polygon for o in self.unmapped.values())
        self._publish_obstacles()

    def _set_sensors(self, request: SetSensors) -> None:
        """PUT /sim/sensors: the GNSS levels to the sensors, the AIS ones to the transmitters, the rain
        to the lidar (its spurious_probability); each replaced whole, the others keeping theirs."""
        levels = request.model_dump(exclude={"op"}, exclude_none=True)
        ais = {name: levels.pop(f"ais_{name}") for name in ("period_s", "sigma_m", "loss") if f"ais_{name}" in levels}
        rain = {"spurious_probability": levels.pop("lidar_rain_rate")} if "lidar_rain_rate" in levels else {}
        self.sensors = replace(self.sensors, **levels)
        self.ais_levels = replace(self.ais_levels, **ais)
        self.lidar_levels = replace(self.lidar_levels, **rain)
        if self.ais is not None:
            self.ais.config = self.ais_levels
        if self.lidar is not None:
            self.lidar.config = self.lidar_levels

    def _reply(self, error: str | None = None, fault_id: str | None = None) -> SimReply:
        return SimReply(
            ok=error is None,
            error=error,
            clock=self.clock(),
            wind=self.wind_message(),
            vessels=tuple(self.vessels),
            traffic=self.traffic_message(),
            sensors=self.sensor_levels(),
            faults=self.faults.infos(self.t),
            fault_id=fault_id,
            obstacles=self.obstacles_message(),
        )

    # ---- outputs

    def sensor_levels(self) -> SensorLevels:
        s, ais = self.sensors, self.ais_levels
        return SensorLevels(
            gnss_sigma_m=s.gnss_sigma_m,
            heading_sigma_rad=s.heading_sigma_rad,
            ais_period_s=ais.period_s,
            ais_sigma_m=ais.sigma_m,
            ais_loss=ais.loss,
            lidar_rain_rate=self.lidar_levels.spurious_probability,
        )

    def clock(self) -> Clock:
        return Clock(t=self.t, time_scale=self.pacer.time_scale, running=self.running)

    def wind_message(self) -> Wind:
        s = self.wind.settings
        return Wind(
            t=self.t,
            speed=s.speed,
            from_angle=s.from_angle,
            gust_std=s.gust_std,
            north=self.wind_ne[0],
            east=self.wind_ne[1],
        )

    def scan(self, vessel: str) -> LidarScan:
        """What the vessel's lidar sees now: the coast, the unmapped obstacles and the hulls of the targets."""
        eta = self.vessels[vessel].state.eta
        seen = np.concatenate([self.obstacles, self._unmapped_edges, segments(list(self.traffic.values()))])
        assert self.lidar is not None  # scanned only when configured
        points = np.round(self.lidar.scan(eta, seen, self._lidar_rng).points_ned, 3)
        return LidarScan(t=self.t, north=eta[0], east=eta[1], psi=eta[2], points=tuple(map(tuple, points)))

    def _scan_due(self) -> bool:
        """A scan every output period, and faster than real time at most LIDAR_MAX_WALL_RATE_HZ per
        wall second (sim/config.py); at once after a clock that went back (a new world)."""
        period = sim_seconds_at_least(self.config.output_period_s, 1.0 / LIDAR_MAX_WALL_RATE_HZ, self.pacer.time_scale)
        return self.t < self._scanned_t or self.t - self._scanned_t >= period - EPS_S

    def _publish_scans(self) -> None:
        assert self.bus is not None
        for vessel in self.vessels:
            scan: LidarScan | None = self.scan(vessel)
            for fault in self.faults.active(vessel, self.t):
                scan = fault.lidar(scan)
            if scan is not None:
                self.bus.publish(keys.lidar(vessel), scan)

    def traffic_message(self) -> Traffic:
        return Traffic(
            t=self.t,
            targets=tuple(
                TargetState(
                    id=t.id,
                    mmsi=t.ais_mmsi,
                    north=t.north,
                    east=t.east,
                    course=t.course,
                    speed=t.speed,
                    length=t.length,
                    beam=t.beam,
                )
                for t in self.traffic.values()
            ),
        )

    def obstacles_message(self) -> Obstacles:
        return Obstacles(t=self.t, obstacles=tuple(self.unmapped.values()))

    def _publish_obstacles(self) -> None:
        """Ground truth for mission metrics (never for planning): at a change, and once a second while
        there are any, for listeners that join later; once more when the last has gone."""
        if self.bus is not None and (self.unmapped or self._obstacles_heard):
            self.bus.publish(keys.OBSTACLES, self.obstacles_message())
            self._obstacles_heard = bool(self.unmapped)

    def _publish_gnss(self, vessel: str) -> None:
        """The GNSS compass's output now, as the vessel's faults leave it."""
        if self.bus is None:
            return
        v = self.vessels[vessel]
        fix = gnss(self.t, v.state, self.sensors, self._nav_rng, restart=v.restart)
        for fault in self.faults.active(vessel, self.t):
            fix = fault.gnss(fix, self._fault_rng)
        v.restart = False
        self.bus.publish(keys.sensors_gnss(vessel), fix)

    def _publish_imu(self, vessel: str) -> None:
        """The IMU's sample over the output period that ends now (none at a vessel's first output)."""
        assert self.bus is not None
        v = self.vessels[vessel]
        if v.sampled is not None and self.t > v.sampled_t + EPS_S:
            sample = imu(self.t, v.state, v.sampled, self.t - v.sampled_t, self.sensors, self._nav_rng)
            for fault in self.faults.active(vessel, self.t):
                sample = fault.imu(sample)
            self.bus.publish(keys.sensors_imu(vessel), sample)
        v.sampled, v.sampled_t = v.state, self.t

    def _publish_outputs(self) -> None:
        if self.bus is None:
            return
        for vid, vessel in self.vessels.items():
            state = vessel.state
            self._publish_gnss(vid)
            self._publish_imu(vid)
            self.bus.publish(
                keys.actuators_state(vid),
                ActuatorState(
                    t=self.t,
                    thrusters=tuple(  # pyright: ignore[reportArgumentType]  # two thrusters; pydantic checks the count
                        ThrusterState(force=f, azimuth=a, rpm=n)
                        for f, a, n in zip(state.thrust, state.azimuth, state.rpm, strict=True)
                    ),
                ),
            )
        self.bus.publish(keys.WIND, self.wind_message())  # before the clock: DP feeds it forward on this tick
        # The clock before the scans: the DP node ticks on it, and ray casting a scan takes ~10 ms
        # of this thread's time; nothing that acts on a tick reads the lidar.
        self.bus.publish(keys.CLOCK, self.clock())
        if self.lidar is not None and self._scan_due():
            self._publish_scans()
            self._scanned_t = self.t
        if self.traffic or self._traffic_heard:
            self.bus.publish(keys.TRAFFIC, self.traffic_message())
            self._traffic_heard = bool(self.traffic)
        if self.ais is not None:
            sentences = self.ais.heard(self.t, self.traffic)
            for vessel in self.vessels if sentences else ():
                self.bus.publish(keys.ais(vessel), AisSentences(t=self.t, sentences=sentences))
        if self._steps % self._obstacles_every == 0:
            self._publish_obstacles()
