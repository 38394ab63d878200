"""The vessel's parameters, loaded once from `params.yaml` (value, unit and source per entry).

`load_params()` returns a frozen `VesselParams`; `PARAMS` is the milliAmpere instance everything
uses. The numpy model (`vessel.kinetics`) and the CasADi builders (`vessel.casadi_model`) read the
same object, which is how "the same parameters" stays true.
"""

from __future__ import annotations

from dataclasses import dataclass, field, fields
from functools import cache
from pathlib import Path

import numpy as np
import yaml

PARAMS_FILE = Path(__file__).with_name("params.yaml")


@dataclass(frozen=True)
class Geometry:
    length: float
    beam: float
    thruster_x: tuple[float, ...]


@dataclass(frozen=True)
class Inertia:
    m11: float
    m22: float
    m23: float
    m32: float
    m33: float


@dataclass(frozen=True)
class Damping:
    X_u: float
    X_absu_u: float
    X_uuu: float
    Y_v: float
    Y_absv_v: float
    Y_absr_v: float
    Y_vvv: float
    Y_r: float
    Y_absv_r: float
    Y_absr_r: float
    N_v: float
    N_absv_v: float
    N_absr_v: float
    N_r: float
    N_absv_r: float
    N_absr_r: float
    N_rrr: float


@dataclass(frozen=True)
class Thrusters:
    force_max: float
    azimuth_rate_max: float
    rpm_max: float
    propeller_time_constant: float
    azimuth_gain: float

    @property
    def k_force(self) -> float:
        """k in f = k·n|n| (N/rpm²), chosen so that f(rpm_max) = force_max."""
        return self.force_max / self.rpm_max**2


@dataclass(frozen=True)
class WindCoefficients:
    rho_air: float
    area_frontal: float
    area_lateral: float
    length_overall: float
    s_L: float
    H_L: float
    delta: float
    kappa: float
    CD_t: float
    CD_lAF: float


@dataclass(frozen=True)
class VesselParams:
    geometry: Geometry
    inertia: Inertia
    damping: Damping
    thrusters: Thrusters
    wind: WindCoefficients
    sources: dict[str, str] = field(hash=False, compare=False, repr=False)

    @property
    def M(self) -> np.ndarray:
        """System inertia matrix, thesis eq. (2.4)."""
        i = self.inertia
        return np.array([[i.m11, 0.0, 0.0], [0.0, i.m22, i.m23], [0.0, i.m32, i.m33]])


_SECTIONS = {
    "geometry": Geometry,
    "inertia": Inertia,
    "damping": Damping,
    "thrusters": Thrusters,
    "wind": WindCoefficients,
}


def load_params(path: Path = PARAMS_FILE) -> VesselParams:
    """Read a parameter file; every field of every section must be present, with a value."""
    raw = yaml.safe_load(path.read_text())
    sections, sources = {}, {}
    for name, cls in _SECTIONS.items():
        entries = raw.get(name) or {}
        missing = [f.name for f in fields(cls) if f.name not in entries]
        if missing:
            raise ValueError(f"{path.name}: section '{name}' lacks {', '.join(missing)}.")
        values = {}
        for f in fields(cls):
            value = entries[f.name]["value"]
            values[f.name] = tuple(float(x) for x in value) if isinstance(value, list) else float(value)
            sources[f"{name}.{f.name}"] = entries[f.name]["source"]
        sections[name] = cls(**values)
    return VesselParams(**sections, sources=sources)


@cache
def default_params() -> VesselParams:
    return load_params()


PARAMS = default_params()
