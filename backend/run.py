"""`make run`: the default shape in one command (CONTRACT.md "Starting it").

A supervisor (backend/supervisor.py) that is also the Zenoh router on FERRY_ZENOH_LISTEN (default
tcp/127.0.0.1:7447), as zenohd is in docker-compose, with its children as clients of it:

    the simulator            python -m sim --map <map> --time-scale <scale> --vessel <id>...
    the observer, per vessel python -m navigation --vessel <id>   (sensors in, navigation out)
    the DP node, per vessel  python -m control --vessel <id>
    the backend              python -m backend.serve   (console, API, mission runner, 3D view)

So the vessel side lives in processes of its own: a plan, a slow request or a crash on the shore
side cannot stall or take down the 10 Hz control loop. A child that dies is restarted, and the
vessel's event log says so. Ctrl-C (or SIGTERM) stops them all.
"""

from __future__ import annotations

import logging
import sys

from backend.core.config import LOG_FORMAT, Settings
from backend.supervisor import Child, Supervisor
from bus import keys
from bus.events import EventLog
from bus.messages import Clock, EventLevel
from bus.process import stop_on_signals
from bus.session import Bus, BusConfig

SOURCE = "supervisor"


def children(settings: Settings, router: str) -> list[Child]:
    """The processes of the default shape, each a client of the supervisor's router."""
    bus_env = {"FERRY_ZENOH_MODE": "client", "FERRY_ZENOH_CONNECT": router, "FERRY_ZENOH_LISTEN": ""}
    python = sys.executable
    vessels = tuple(settings.vessels)
    simulator = (python, "-m", "sim", "--map", settings.map, "--time-scale", str(settings.time_scale))
    return [
        Child("the simulator", simulator + tuple(a for v in vessels for a in ("--vessel", v)), vessels, bus_env),
        *(
            Child(f"the navigation observer of '{v}'", (python, "-m", "navigation", "--vessel", v), (v,), bus_env)
            for v in vessels
        ),
        *(Child(f"the DP node of '{v}'", (python, "-m", "control", "--vessel", v), (v,), bus_env) for v in vessels),
        Child(
            "the backend",
            (python, "-m", "backend.serve"),
            vessels,
            {
                **bus_env,
                "FERRY_OPERATOR_TOKEN": settings.operator_token or "",
                "FERRY_OBSERVER_TOKEN": settings.observer_token or "",
            },
        ),
    ]


def main() -> int:
    try:
        settings = Settings().with_tokens()
        bus_config = BusConfig.from_env()
    except ValueError as error:
        print(f"ferry: {error}", file=sys.stderr)
        return 2
    logging.basicConfig(level=settings.log_level.upper(), format=LOG_FORMAT)
    base = f"http://{settings.host}:{settings.port}"
    print(
        f"\n  Ferry console:   {base}/?token={settings.operator_token}\n"
        f"  API:             {base}/api/v1  (OpenAPI at {base}/openapi.json)\n"
        f"  Operator token:  {settings.operator_token}\n"
        f"  Observer token:  {settings.observer_token}\n",
        flush=True,
    )
    stop = stop_on_signals()
    router = BusConfig(mode="router", listen=bus_config.listen, connect=bus_config.connect)
    with Bus(router) as bus:
        clock = Clock(t=0.0, time_scale=settings.time_scale, running=False)

        def heard(_key: str, message: Clock) -> None:
            nonlocal clock
            clock = message

        # Kept in this process until the backend has them: it is often the backend that died.
        events = {v: EventLog(bus, v, SOURCE) for v in settings.vessels}

        def announce(vessel: str, level: EventLevel, sentence: str) -> None:
            events[vessel].publish(clock.t, level, sentence)

        bus.subscribe(keys.CLOCK, Clock, heard)

        Supervisor(children(settings, router.listen[0]), announce).run(stop)
    return 0


if __name__ == "__main__":
    sys.exit(main())
