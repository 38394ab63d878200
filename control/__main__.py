"""Run the vessel-side DP node alone, as it runs aboard (the distributed shape; docker-compose's
`control-<vessel>`):

    python -m control --vessel milliampere

The bus is configured from FERRY_ZENOH_* (bus.session.BusConfig.from_env). Stops on SIGINT/SIGTERM.
"""

from __future__ import annotations

from bus.process import run_node
from control.node import ControlNode


def main() -> None:
    run_node("python -m control", __doc__, ControlNode, "DP control")


if __name__ == "__main__":
    main()
