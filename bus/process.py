"""A vessel-side node run alone, as it runs aboard, in a process of its own (`python -m control`,
`python -m navigation`; docker-compose's `control-<vessel>` and `navigation-<vessel>`, and `make
run`'s supervisor, start the same):

    run_node(prog, doc, make, what)   --vessel, logging, the bus from FERRY_ZENOH_*
                                      (bus.session.BusConfig.from_env), until SIGINT or SIGTERM
    stop = stop_on_signals(); ...; wait_until(stop)     the same stop for a process of another shape
"""

from __future__ import annotations

import argparse
import logging
import signal
import threading
from collections.abc import Callable
from typing import Protocol

from bus.keys import DEFAULT_VESSEL
from bus.session import Bus, BusConfig

SIGNAL_POLL_S = 0.2
"""How often a waiting main thread looks for a stop signal (wall s; our choice): see wait_until."""


class Node(Protocol):
    def close(self) -> None: ...


def stop_on_signals() -> threading.Event:
    """An event that SIGTERM or SIGINT sets (SIGTERM is also what the supervisor's death sends)."""
    stop = threading.Event()
    signal.signal(signal.SIGTERM, lambda *_: stop.set())
    signal.signal(signal.SIGINT, lambda *_: stop.set())
    return stop


def wait_until(stop: threading.Event) -> None:
    """Block the main thread until `stop` is set, waking to let Python run signal handlers: a handler
    runs only in the main thread, and when the kernel hands the signal to one of Zenoh's threads a bare
    `stop.wait()` never returns (a DP node outlived its supervisor's `kill -9` that way)."""
    while not stop.wait(SIGNAL_POLL_S):
        pass


def run_node(prog: str, doc: str | None, make: Callable[[Bus, str], Node], what: str) -> None:
    """Parse --vessel, open the bus, make the vessel's node on it and run until told to stop; `doc`
    is the module's docstring, whose first line describes the command."""
    parser = argparse.ArgumentParser(prog=prog, description=(doc or "").partition("\n")[0])
    parser.add_argument("--vessel", default=DEFAULT_VESSEL)
    args = parser.parse_args()
    logging.basicConfig(level=logging.INFO, format="%(asctime)s %(levelname)s %(name)s: %(message)s")
    stop = stop_on_signals()
    with Bus(BusConfig.from_env()) as bus:
        node = make(bus, args.vessel)
        logging.info("%s for %s", what, args.vessel)
        wait_until(stop)
        node.close()
