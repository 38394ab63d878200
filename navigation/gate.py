"""One GNSS quantity (position, or heading) aiding the filter: each measurement is gated on its
normalised innovation squared (Bar-Shalom, Li and Kirubarajan 2001, *Estimation with Applications
to Tracking and Navigation*, §5.4); a run of rejections is a jump, announced once it has lasted
ANNOUNCE_AFTER fixes, and an offset that persists ACCEPT_AFTER_S is accepted.

    Aiding(what, coasting_on, gate, describe).judge(t, d2, offset) -> Verdict, sentences
    Aiding(...).lost(t) -> sentences

`state` says what the last measurement did (bus.messages.AidingState). Sentences are (level, text),
for the vessel's event log.
"""

from __future__ import annotations

import enum
from collections.abc import Callable

from bus.messages import AidingState, EventLevel
from navigation.config import ACCEPT_AFTER_S, ANNOUNCE_AFTER

Said = tuple[EventLevel, str]


class Verdict(enum.Enum):
    USE = "use"
    REJECT = "reject"
    ACCEPT = "accept"
    """The offset has persisted: the estimate moves to the measurement."""


class Aiding:
    def __init__(self, what: str, coasting_on: str, gate: float, describe: Callable[[float], str]):
        """`what` names the quantity ("GNSS position"), `describe` an offset of it ("3.0 m")."""
        self.what, self.coasting_on, self.gate, self.describe = what, coasting_on, gate, describe
        self.state: AidingState = "gnss"
        self._since: float | None = None  # first fix of the current run of rejected or lost ones
        self._count = 0  # fixes in that run

    def judge(self, t: float, d2: float, offset: float) -> tuple[Verdict, list[Said]]:
        """A valid measurement whose innovation has d2 and is `offset` away from the estimate."""
        said = self._back(t) if self.state == "lost" else []
        if d2 <= self.gate:
            if self.state == "rejected" and self._count >= ANNOUNCE_AFTER and self._since is not None:
                said.append(("info", f"{self.what} agrees with the estimate again after {t - self._since:.1f} s."))
            self._clear("gnss")
            return Verdict.USE, said
        if self.state != "rejected":
            self.state, self._since, self._count = "rejected", t, 0
        self._count += 1
        assert self._since is not None
        if self._count == ANNOUNCE_AFTER:
            said.append(
                (
                    "warning",
                    f"{self.what} jumped {self.describe(offset)} from the estimate: rejected, "
                    f"coasting on {self.coasting_on}.",
                )
            )
        if t - self._since >= ACCEPT_AFTER_S:
            said.append(
                (
                    "warning",
                    f"{self.what} stayed {self.describe(offset)} off for {ACCEPT_AFTER_S:g} s: accepted, "
                    "the estimate moves to it.",
                )
            )
            self._clear("gnss")
            return Verdict.ACCEPT, said
        return Verdict.REJECT, said

    def lost(self, t: float) -> list[Said]:
        """No valid measurement this instant."""
        if self.state != "lost":
            self.state, self._since, self._count = "lost", t, 0
        self._count += 1
        if self._count == ANNOUNCE_AFTER:
            return [("warning", f"{self.what} lost: coasting on {self.coasting_on}.")]
        return []

    def restart(self) -> None:
        self._clear("gnss")

    def _back(self, t: float) -> list[Said]:
        announced = self._count >= ANNOUNCE_AFTER
        assert self._since is not None
        back: list[Said] = [("info", f"{self.what} is back after {t - self._since:.1f} s.")] if announced else []
        self._clear("gnss")
        return back

    def _clear(self, state: AidingState) -> None:
        self.state, self._since, self._count = state, None, 0
