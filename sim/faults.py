"""Faults injected into the simulated vessel (CONTRACT.md `POST /sim/faults`; issue 19 item 1).

    Faults().add(vessel, kind, params, start_t, duration_s, now) -> Injected    FaultError: a sentence
    past_start(start_t, now) -> str | None                                      a start the clock has passed
    Faults().active(vessel, t) -> list[Fault]                                   in the order added

A kind is one small class: its fields are the kind's own parameters (checked by pydantic, so a
wrong one is a sentence), and it overrides what it changes of the vessel's sensors (gnss, imu,
lidar) or of what drives its thrusters (thrusters); the rest pass through. Whether a fault acts
is decided on sim time alone (from start_t, for duration_s or until removed), so a run at time
scale 'max' is the same every time.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace
from typing import Annotated, ClassVar

import numpy as np
from pydantic import BaseModel, ConfigDict, Field, ValidationError

from bus.messages import FaultInfo, GnssFix, ImuSample, LidarScan
from bus.ticks import EPS_S
from sim.plant import SimState, ThrusterCmd


class FaultError(ValueError):
    """A fault that cannot be injected; the message is one sentence saying why."""


class Fault(BaseModel):
    """What a fault does; each method returns its input unchanged unless the kind overrides it."""

    model_config = ConfigDict(extra="forbid", frozen=True, allow_inf_nan=False)
    kind: ClassVar[str]

    def gnss(self, fix: GnssFix, rng: np.random.Generator) -> GnssFix:
        return fix

    def imu(self, sample: ImuSample) -> ImuSample:
        return sample

    def thrusters(self, cmd: ThrusterCmd, state: SimState) -> ThrusterCmd:
        """What the thrusters are driven to this step, from the command and their state."""
        return cmd

    def lidar(self, scan: LidarScan | None) -> LidarScan | None:
        """The scan published, or None for none."""
        return scan


Pod = Annotated[int, Field(ge=0, le=1, description="0 the fore thruster, 1 the aft")]


class GnssLoss(Fault):
    """The receiver has no fix: no position, and no heading (a GNSS compass's heading needs one too)."""

    kind: ClassVar[str] = "gnss_loss"

    def gnss(self, fix: GnssFix, rng: np.random.Generator) -> GnssFix:
        return fix.model_copy(update={"position_valid": False, "heading_valid": False})


class GnssDegraded(Fault):
    """The fix gets worse (RTK lost: a float or single-point solution): white noise of sigma_m per
    axis on top of the usual."""

    kind: ClassVar[str] = "gnss_degraded"
    sigma_m: float = Field(gt=0.0, le=100.0, description="m, 1-sigma per horizontal axis")

    def gnss(self, fix: GnssFix, rng: np.random.Generator) -> GnssFix:
        north, east = rng.normal(0.0, self.sigma_m, 2)
        std = math.hypot(fix.position_std, self.sigma_m)  # the receiver knows its solution is worse
        return fix.model_copy(update={"north": fix.north + north, "east": fix.east + east, "position_std": std})


class GnssJump(Fault):
    """The reported position steps by (north_m, east_m) while the fault lasts (Paper H's sea trial saw
    such jumps at about 170 s and 660 s)."""

    kind: ClassVar[str] = "gnss_jump"
    north_m: float = Field(ge=-1000.0, le=1000.0)
    east_m: float = Field(ge=-1000.0, le=1000.0)

    def gnss(self, fix: GnssFix, rng: np.random.Generator) -> GnssFix:
        return fix.model_copy(update={"north": fix.north + self.north_m, "east": fix.east + self.east_m})


class HeadingLoss(Fault):
    """The compass loses its heading (one antenna shadowed); the position stays."""

    kind: ClassVar[str] = "heading_loss"

    def gnss(self, fix: GnssFix, rng: np.random.Generator) -> GnssFix:
        return fix.model_copy(update={"heading_valid": False})


class NavDropout(Fault):
    """No navigation at all: the GNSS and the IMU report nothing usable (a failed sensor bus)."""

    kind: ClassVar[str] = "nav_dropout"

    def gnss(self, fix: GnssFix, rng: np.random.Generator) -> GnssFix:
        return GnssLoss().gnss(fix, rng)

    def imu(self, sample: ImuSample) -> ImuSample:
        return sample.model_copy(update={"valid": False})


class ThrusterLoss(Fault):
    """One pod gives no force (a tripped motor drive): its propeller runs down, as its rpm feedback
    shows; its azimuth still turns."""

    kind: ClassVar[str] = "thruster_loss"
    pod: Pod

    def thrusters(self, cmd: ThrusterCmd, state: SimState) -> ThrusterCmd:
        return replace(cmd, force=_with(cmd.force, self.pod, 0.0))


class AzimuthStuck(Fault):
    """One pod's azimuth stays where it is (a seized slewing gear); its propeller still answers."""

    kind: ClassVar[str] = "azimuth_stuck"
    pod: Pod

    def thrusters(self, cmd: ThrusterCmd, state: SimState) -> ThrusterCmd:
        return replace(cmd, azimuth=_with(cmd.azimuth, self.pod, float(state.azimuth[self.pod])))


class ThrustReduced(Fault):
    """One pod (or, without `pod`, both) gives only `factor` of the force asked for (a fouled
    propeller, a derated drive)."""

    kind: ClassVar[str] = "thrust_reduced"
    factor: float = Field(ge=0.0, lt=1.0, description="the share of the commanded force delivered")
    pod: Pod | None = None

    def thrusters(self, cmd: ThrusterCmd, state: SimState) -> ThrusterCmd:
        force = cmd.force
        for pod in (0, 1) if self.pod is None else (self.pod,):
            force = _with(force, pod, force[pod] * self.factor)
        return replace(cmd, force=force)


class LidarSilence(Fault):
    """The lidar publishes nothing (a failed unit or its link)."""

    kind: ClassVar[str] = "lidar_silence"

    def lidar(self, scan: LidarScan | None) -> LidarScan | None:
        return None


def _with(pair: tuple[float, float], index: int, value: float) -> tuple[float, float]:
    return (value, pair[1]) if index == 0 else (pair[0], value)


KINDS: dict[str, type[Fault]] = {
    k.kind: k
    for k in (
        GnssLoss,
        GnssDegraded,
        GnssJump,
        HeadingLoss,
        NavDropout,
        ThrusterLoss,
        AzimuthStuck,
        ThrustReduced,
        LidarSilence,
    )
}


def make(kind: str, params: dict[str, float]) -> Fault:
    """The fault of `kind` with its parameters, or FaultError saying what is wrong."""
    cls = KINDS.get(kind)
    if cls is None:
        raise FaultError(f"Unknown fault kind '{kind}'; known: {', '.join(KINDS)}.")
    try:
        return cls(**params)
    except ValidationError as error:
        first = error.errors()[0]
        where = ".".join(str(p) for p in first["loc"]) or kind
        message = "is not a parameter of this kind" if first["type"] == "extra_forbidden" else first["msg"]
        raise FaultError(f"Fault '{kind}': {where} {message[0].lower()}{message[1:]}.") from error


def past_start(start_t: float | None, now: float) -> str | None:
    """The sentence for a start_t the clock has passed already, or None."""
    if start_t is None or start_t >= now - EPS_S:
        return None
    return f"start_t {start_t:g} s is past (the simulator is at {now:.1f} s); leave it out to start now."


@dataclass(frozen=True)
class Injected:
    id: str
    vessel: str
    fault: Fault
    start_t: float
    duration_s: float | None

    def active(self, t: float) -> bool:
        ends = math.inf if self.duration_s is None else self.start_t + self.duration_s
        return self.start_t - EPS_S <= t < ends - EPS_S

    def info(self, t: float) -> FaultInfo:
        return FaultInfo(
            id=self.id,
            vessel=self.vessel,
            kind=self.fault.kind,
            params=self.fault.model_dump(exclude_none=True),  # an optional field left out is not a number
            start_t=self.start_t,
            duration_s=self.duration_s,
            active=self.active(t),
        )


class Faults:
    """The faults the simulator holds (its thread only), numbered f1, f2, ... in the order added."""

    def __init__(self) -> None:
        self._faults: dict[str, Injected] = {}
        self._added = 0

    def add(
        self,
        vessel: str,
        kind: str,
        params: dict[str, float],
        start_t: float | None,
        duration_s: float | None,
        now: float,
    ) -> Injected:
        fault = make(kind, params)
        if (sentence := past_start(start_t, now)) is not None:
            raise FaultError(sentence)
        self._added += 1
        injected = Injected(f"f{self._added}", vessel, fault, now if start_t is None else start_t, duration_s)
        self._faults[injected.id] = injected
        return injected

    def remove(self, fault_id: str) -> bool:
        return self._faults.pop(fault_id, None) is not None

    def active(self, vessel: str, t: float) -> list[Fault]:
        return [f.fault for f in self._faults.values() if f.vessel == vessel and f.active(t)]

    def infos(self, t: float) -> tuple[FaultInfo, ...]:
        return tuple(f.info(t) for f in self._faults.values())
