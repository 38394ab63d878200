"""The lidar perception's time per scan (missions.perception), p50 and p95: bench.navigation's
perception section (issue 18), `report()`.

A quay scan: the vessel at a berth alongside a quay, lidar returns off the coast to 100 m, a boat of
10 m x 3 m moored 2.5 m beyond the bow at Ravnkloa, 2 % of the rays returning rain: Ravnkloa's Fosenkaia berth,
and Paper H's docking pose at Brattøra (a longer, more jagged coast). Scans are made first, so only
the perception is timed, and it is fed them in order, as the runner is (persistence needs them all).
"""

from __future__ import annotations

import numpy as np

from bench._harbour import timed
from bus.messages import LidarScan
from maps import load_map
from maps.geometry import ring_segments
from missions.perception import Perception
from sim.lidar import Lidar, LidarConfig

SCANS = 300  # 30 s at 10 Hz
RAIN = 0.02
QUAYS = {  # map: (berth, the corners of a boat moored beside it, or none)
    "ravnkloa": ("fosenkaia", np.array([[46.9, 25.0], [46.9, 35.0], [49.9, 35.0], [49.9, 25.0]])),
    "brattora": ("breakwater_quay", None),
}


def quay_scans(map_id: str, count: int = SCANS) -> tuple[Perception, list[LidarScan]]:
    harbour = load_map(map_id)
    berth, boat = QUAYS[map_id]
    eta = harbour.berths[berth].eta
    segments = harbour.land_edges if boat is None else np.concatenate([harbour.land_edges, ring_segments(boat)])
    lidar, rng = Lidar(LidarConfig(spurious_probability=RAIN)), np.random.default_rng(0)
    scans = []
    for k in range(count):
        points = lidar.scan(eta, segments, rng).points_ned
        scans.append(LidarScan(t=0.1 * k, north=eta[0], east=eta[1], psi=eta[2], points=tuple(map(tuple, points))))
    return Perception(harbour.land), scans


def measure(map_id: str) -> tuple[np.ndarray, int, int]:
    """(n, 2) [wall, cpu] seconds per scan, the points per scan, and the points kept at the end."""
    perception, scans = quay_scans(map_id)
    seconds = np.array([timed(lambda s=s: perception.update(s)) for s in scans])
    return seconds, len(scans[-1].points), len(perception.points)


def report() -> None:
    for map_id, (berth, _) in QUAYS.items():
        seconds, returns, kept = measure(map_id)
        wall, cpu = (np.percentile(x * 1e3, [50, 95]) for x in seconds.T)
        print(
            f"perception, quay scan at {map_id}/{berth} ({returns} returns, {RAIN:.0%} rain, {kept} kept): "
            f"wall p50 {wall[0]:5.2f} ms p95 {wall[1]:5.2f} ms   cpu p50 {cpu[0]:5.2f} ms p95 {cpu[1]:5.2f} ms "
            f"({len(seconds)} scans)"
        )


if __name__ == "__main__":
    report()
