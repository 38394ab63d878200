"""Run the simulator alone, as its own process (the distributed shape; docker-compose's `sim`):

    python -m sim --vessel milliampere --map brattora --time-scale 1 --north 24 --east 31 --heading-deg -80

`--vessel` once per vessel (`make run`'s supervisor gives each). The map (default FERRY_MAP, else
brattora) is what the lidar sees; without a pose the vessels start at the map's first berth, as
under `make run`. The time scale defaults to FERRY_TIME_SCALE, else 1. The sensors are realistic
(sim.config.SensorSettings) unless `--sensors ideal`. The bus is configured
from FERRY_ZENOH_* (bus.session.BusConfig.from_env). Stops on SIGINT/SIGTERM.
"""

from __future__ import annotations

import argparse
import logging
import math
import os

import numpy as np

from bus.keys import DEFAULT_VESSEL
from bus.process import stop_on_signals, wait_until
from bus.session import Bus, BusConfig
from maps.harbour import HarbourMap
from maps.loader import MapNotFound, load_map
from sim.config import IDEAL_SENSORS, SensorSettings, SimConfig
from sim.lidar import LidarConfig
from sim.plant import SimState
from sim.simulator import Simulator
from vessel.angles import wrap_angle

SENSORS = {"default": SensorSettings(), "ideal": IDEAL_SENSORS}


def time_scale(text: str):
    if text == "max":
        return text
    value = float(text)
    if not (math.isfinite(value) and value > 0):
        raise argparse.ArgumentTypeError("a time scale is a positive number or 'max'")
    return value


def start_pose(args: argparse.Namespace, harbour: HarbourMap) -> np.ndarray:
    """The pose given, any part left out at 0; none given: the map's first berth (Services.start_berth)."""
    given = (args.north, args.east, args.heading_deg)
    if given == (None, None, None):
        return next(iter(harbour.berths.values())).eta
    north, east, heading_deg = (0.0 if value is None else value for value in given)
    return np.array([north, east, wrap_angle(math.radians(heading_deg))])


def main() -> None:
    parser = argparse.ArgumentParser(prog="python -m sim", description=(__doc__ or "").partition("\n")[0])
    parser.add_argument("--vessel", action="append", help=f"a vessel id, once per vessel (default {DEFAULT_VESSEL})")
    parser.add_argument("--map", default=os.environ.get("FERRY_MAP", "brattora"), help="map id (maps/data)")
    parser.add_argument("--time-scale", type=time_scale, default=os.environ.get("FERRY_TIME_SCALE", "1"))
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--north", type=float, help="m (default: the map's first berth)")
    parser.add_argument("--east", type=float, help="m")
    parser.add_argument("--heading-deg", type=float, help="deg")
    parser.add_argument(
        "--sensors", choices=SENSORS, default="default", help="sensor noise: realistic (default) or none (ideal)"
    )
    args = parser.parse_args()
    logging.basicConfig(level=logging.INFO, format="%(asctime)s %(levelname)s %(name)s: %(message)s")

    stop = stop_on_signals()
    try:
        harbour = load_map(args.map)
    except MapNotFound as error:
        parser.error(str(error))
    vessels = args.vessel or [DEFAULT_VESSEL]
    start = start_pose(args, harbour)
    config = SimConfig(seed=args.seed, lidar=LidarConfig(), sensors=SENSORS[args.sensors])
    with Bus(BusConfig.from_env()) as bus:
        simulator = Simulator(
            {vessel: SimState(eta=start) for vessel in vessels},
            bus=bus,
            config=config,
            time_scale=args.time_scale,
            obstacles=harbour.land_edges,
            origin=harbour.origin,
        )
        simulator.start()
        logging.info("Simulating %s in %s at time scale %s", ", ".join(vessels), args.map, args.time_scale)
        wait_until(stop)
        simulator.stop()


if __name__ == "__main__":
    main()
