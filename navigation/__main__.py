"""Run the vessel side's navigation observer alone, as it runs aboard (the distributed shape;
docker-compose's `navigation-<vessel>`; `make run`'s supervisor starts the same):

    python -m navigation --vessel milliampere

A process of its own, apart from the DP node's, so that navigation outlives a DP node that dies
(and the operator still sees where the vessel is and that it stops). The bus is configured from
FERRY_ZENOH_* (bus.session.BusConfig.from_env). Stops on SIGINT/SIGTERM.
"""

from __future__ import annotations

from bus.process import run_node
from navigation.node import NavigationNode


def main() -> None:
    run_node("python -m navigation", __doc__, NavigationNode, "Navigation observer")


if __name__ == "__main__":
    main()
