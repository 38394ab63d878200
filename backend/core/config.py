"""The backend's settings: one pydantic-settings class, read from FERRY_* environment variables
(CONTRACT.md, "Starting it")."""

from __future__ import annotations

import ipaddress
import secrets
from pathlib import Path
from typing import Literal

from pydantic import Field, field_validator
from pydantic_settings import BaseSettings, SettingsConfigDict

from bus.keys import DEFAULT_VESSEL
from bus.messages import TimeScale
from missions.responses import LinkAction

CONTROL_LEASE_S = 10.0
"""Choice (issue 22): command authority lapses this long (wall s) after its holder last renewed it: a
console renews every 3 s (frontend/src/config.ts CONTROL_RENEW_MS), so two lost renewals in a row
keep it, and a closed or crashed console frees the vessel within ten seconds."""

CLIENT_HEADER = "X-Ferry-Client"
"""The request header naming the console (or script) that sends a command, for command authority."""


class Settings(BaseSettings):
    model_config = SettingsConfigDict(env_prefix="FERRY_", extra="ignore")

    host: str = "127.0.0.1"
    port: int = Field(default=8000, ge=1, le=65535)
    map: str = "brattora"
    time_scale: TimeScale = 1.0
    operator_token: str | None = None
    observer_token: str | None = None
    data_dir: Path = Path("data")
    database_url: str | None = None
    """SQLAlchemy URL; default SQLite in data_dir. A PostgreSQL URL works unchanged."""
    cors_origins: list[str] = []
    """Origins allowed to call the API from a browser; none by default (CORS closed)."""
    viser_port: int = Field(default=8080, ge=0, le=65535)
    """The 3D view's port; 0 turns the view off."""
    vessels: list[str] = [DEFAULT_VESSEL]
    log_level: Literal["debug", "info", "warning", "error"] = "info"
    control_lease_s: float = Field(default=CONTROL_LEASE_S, gt=0)
    """Wall seconds command authority lasts unrenewed (CONTROL_LEASE_S; shorter in tests)."""
    link_action: LinkAction = "continue"
    """What a running mission does when every operator console has been gone for LINK_LOST_S
    (docs/fault-responses.md): `continue` with the alarm, or `hold` until an operator resumes it.
    Continue by default, as scripts drive missions with no console open."""

    prebuild_planners: bool = True
    """Build the planners' solvers at start-up in the background (backend.prebuild), so that no first
    plan waits for one; GET /health's planners_ready says when they are. Off in the test suite's apps
    (tests/conftest.py), whose minutes of background CPU would slow every other test."""

    @field_validator("time_scale", mode="before")
    @classmethod
    def _parse_time_scale(cls, value):
        return value if value == "max" else float(value)

    @property
    def is_local(self) -> bool:
        try:
            return ipaddress.ip_address(self.host).is_loopback
        except ValueError:
            return self.host == "localhost"

    def with_tokens(self) -> Settings:
        """Settings with both tokens set: unset ones are generated, but only when bound to loopback;
        a server reachable from elsewhere must be given its secrets."""
        if not self.is_local and not (self.operator_token and self.observer_token):
            raise ValueError(f"Binding to {self.host} needs FERRY_OPERATOR_TOKEN and FERRY_OBSERVER_TOKEN set.")
        return self.model_copy(
            update={
                "operator_token": self.operator_token or secrets.token_urlsafe(24),
                "observer_token": self.observer_token or secrets.token_urlsafe(24),
            }
        )


MAX_COORDINATE_M = 10_000.0
"""Choice: the API takes NED coordinates within 10 km of the map's origin, beyond any harbour map
(Brattøra's is under 1 km across): a point at 1e308 m used to be accepted, and a docking obstacle
there took 10.8 s to solve."""

MAX_WEBSOCKET_URL_BYTES = 2048
"""Choice: the longest URL (path and query) a WebSocket handshake may carry: the telemetry URL with a
vessel id and a token is about a hundred bytes, and a 10,000-character one used to hang the handshake."""

DEAD_AFTER_S = 0.8
"""Choice: a component unheard for this much wall time is dead: four heartbeats missed
(bus.heartbeat.HEARTBEAT_PERIOD_S), so the operator learns of it within a second."""

LOST_AFTER_S = 2.0
"""Choice: a vessel-side component silent this long fails the running mission. Longer than
DEAD_AFTER_S because on a loaded two-core machine a live heartbeat has come 0.6 s late (the e2e
suite beside other work, load average 24); the vessel side is safe meanwhile on its own (the
thrusters' 0.5 s command timeout, the DP node's hold)."""

WATCH_PERIOD_S = 0.1
"""Choice: how often the health watch looks (wall s)."""

NAV_STALE_S = 0.5
"""Choice: navigation older than this (wall s, while the vessel's clock runs) is not served as current:
five missed messages at time scale 1, so the operator is told within a second."""

NEVER_HEARD_S = 5.0
"""Choice: a vessel-side component not heard this long after the backend started is reported missing."""

SAFE_MODE_ACK_S = 1.0
"""Choice: wall seconds POST safe-mode waits for the DP node to say it has taken safe mode, before 503."""

MANUAL_MAX_RTT_S = 0.5
"""Choice: manual control is refused while the console's round trip over the telemetry WebSocket is
longer than this: the operator steers by a picture at least half of it old, and a dead-man command
(0.5 s of wall time, frontend/src/config.ts) would act for as long as it took to see its effect.
GET /health gives it to the console, which refuses before sending (frontend/src/link.ts)."""

MANUAL_MAX_TELEMETRY_AGE_S = 1.0
"""Choice (issue 22): manual control is refused while the newest state the console has is older than
this (wall s): ten missed 10 Hz state messages. Given to the console as MANUAL_MAX_RTT_S is."""

HEALTH_PUBLISH_S = 1.0
"""Choice: WebSocket clients get the components' health this often (wall s), and at once on a change."""

LOG_FORMAT = "%(asctime)s %(levelname)s %(name)s: %(message)s"

RESTART_DELAY_S = 1.0
"""Choice: wall seconds the supervisor waits before it restarts a child that died (`make run`)."""

RESTART_DELAY_MAX_S = 10.0
"""Choice: the delay doubles for a child that dies again soon after a start, up to this."""

RESTART_STABLE_S = 10.0
"""Choice: a child that ran this long before dying is restarted after RESTART_DELAY_S again."""

STOP_TIMEOUT_S = 10.0
"""Choice: wall seconds the children get to stop on Ctrl-C before they are killed."""

UVICORN_OPTIONS = {
    "http": "backend.http_protocol:BoundedHttpToolsProtocol",
    "loop": "uvloop",
    "access_log": False,
    "ws_per_message_deflate": False,
}
"""Choice: the C HTTP parser (httptools, bounding a WebSocket URL: backend/http_protocol.py) and event
loop, no access log and uncompressed WebSocket messages, because the pure-Python ones, and deflate run
once per message per client, cost much of the server's CPU under load (docs/tuning.md, bench/api.py);
commands are logged anyway, in the audit table."""

PLAN_WORKERS = 1
"""Choice: API plans run in one worker process. A plan is single-threaded (one Ipopt, OpenBLAS on one
thread), so one worker takes at most one of this machine's two cores and leaves the other to the
vessel side and the mission runner; a second worker would let two queries take both."""
PLAN_MAX_WAITING = 4
"""Choice: plans that may wait for a worker; one more is answered 503. Four transit plans of a few
seconds each is about as long as a client would wait for an answer."""
PLAN_RETRY_AFTER_S = 10
"""Choice: the Retry-After of a 503 from busy planners, about one transit plan's wall time."""
PLAN_NICENESS = 10
"""Choice: how much lower the workers' CPU priority is (os.nice): the vessel side (simulator, DP node,
runner) must win the CPU when a plan competes for it; a query can take longer."""
