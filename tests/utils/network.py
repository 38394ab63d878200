"""Loopback endpoints for tests: every bus in a test listens on its own free port."""

from __future__ import annotations

import socket

from bus.session import BusConfig


def free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def loopback_endpoint() -> str:
    return f"tcp/127.0.0.1:{free_port()}"


def peer_config(listen: str | None = None, connect: str | None = None) -> BusConfig:
    return BusConfig(listen=(listen,) if listen else (), connect=(connect,) if connect else ())
