"""The mission archive: every mission outlives the runner's memory, and the backend's own death. Its
public document goes to the database at each transition and every SAVE_PERIOD_S while it runs (its
metrics move continuously), with its state transitions; its vessel's bus traffic is recorded to
`<data_dir>/recordings/<mission id>.mcap` from start until the mission ends, with the plan and convex
set it tracks. At start-up a recording a crash left unfinished is recovered, and a mission that was
under way is ended as interrupted, with the metrics and history it was last kept with."""

from __future__ import annotations

import logging
import threading
from pathlib import Path

from backend.api.schemas import MissionPublic
from backend.db import Database, missions
from backend.recording import Recorder, finished, recover
from backend.views import mission_public
from bus import keys
from bus.session import Bus
from missions.mission import Mission
from missions.runner import MissionRunner

log = logging.getLogger(__name__)

INTERRUPTED = "The backend stopped during this mission; it did not resume."
SAVE_PERIOD_S = 1.0
"""Choice: wall seconds between saves of a running mission's document: what a crash of the backend
can lose of its metrics (at time scale 1, a metre or so of a transit)."""
TERMINAL = ("Finished", "Failed")


class MissionArchive:
    def __init__(self, db: Database, bus: Bus, runner: MissionRunner, vessels: list[str], data_dir: Path):
        self.db, self.runner = db, runner
        self.recordings = data_dir / "recordings"
        self._recorders = {
            v: Recorder(bus, runner.harbour, (f"{keys.ROOT}/{v}/**", f"{keys.ROOT}/world/**", keys.CLOCK))
            for v in vessels
        }
        self._recording: dict[str, str] = {}  # vessel -> id of the mission being recorded
        self.interrupted: list[MissionPublic] = []
        """The missions this start found under way and ended (backend.alarm_sources warns of each)."""
        self._lock = threading.Lock()  # one save at a time, so a periodic one never undoes a transition's
        self._recover_recordings()
        self._close_interrupted()
        runner.on_transition.append(self.keep)
        self._stop = threading.Event()
        self._saver = threading.Thread(target=self._save_running, name="mission-archive", daemon=True)
        self._saver.start()

    def keep(self, mission: Mission) -> None:
        """Store the mission as it is now; start or end its recording as it starts or ends."""
        with self._lock:
            self._save(mission)
            self.db.record_transition(mission.id, mission.state, mission.ctx.now)
            recording = self._recording.get(mission.vessel)
            if mission.running:
                if recording != mission.id:
                    self._recorders[mission.vessel].start(self.recording_path(mission.id))
                    self._recording[mission.vessel] = mission.id
                self._show(mission)
            elif mission.terminal and recording == mission.id:
                self._recorders[mission.vessel].stop()
                del self._recording[mission.vessel]

    def archived(self) -> list[MissionPublic]:
        """Missions the database holds (newest first), as they were last kept."""
        return [MissionPublic(**row["document"]) for row in self.db.rows(missions, limit=1000)]

    def recording_path(self, mission_id: str) -> Path:
        return self.recordings / f"{mission_id}.mcap"

    def close(self) -> None:
        """Stop keeping: from here on the runner's transitions (its own shutdown's) are not stored."""
        self._stop.set()
        self._saver.join(timeout=2 * SAVE_PERIOD_S)
        self.runner.on_transition.remove(self.keep)
        for recorder in self._recorders.values():
            recorder.stop()

    def _show(self, mission: Mission) -> None:
        """The plan and convex set in use to the recording (as the console gets them: at transitions and
        every SAVE_PERIOD_S, when new)."""
        recorder = self._recorders[mission.vessel]
        recorder.show_mission(mission.vessel, mission.ctx.now, mission.plan, mission.convex_set)

    def _save(self, mission: Mission) -> None:
        self.db.save_mission(mission_public(mission, self.runner).model_dump(mode="json"), t=mission.ctx.now)

    def _save_running(self) -> None:
        while not self._stop.wait(SAVE_PERIOD_S):
            for vessel in self._recorders:
                mission = self.runner.current(vessel)
                with self._lock:
                    if mission is None or not mission.running or self._stop.is_set():
                        continue
                    try:
                        self._save(mission)
                        self._show(mission)
                    except Exception:  # a failed save must not end the saving for good
                        log.exception("Could not keep mission %s", mission.id)

    def _recover_recordings(self) -> None:
        """A recording the backend did not finish (it died) is rewritten from the chunks it did write."""
        for path in sorted(self.recordings.glob("*.mcap")):
            if not finished(path):
                recover(path)

    def _close_interrupted(self) -> None:
        """A mission that was under way when the backend stopped has ended, and says why: Failed from
        the bus time it was last kept at, its metrics as they were then."""
        for row in self.db.rows(missions, limit=1000):
            document = row["document"]
            if document["state"] in TERMINAL:
                continue
            t = row["t"] if row["t"] is not None else max(e["entered_t"] for e in document["history"])
            history = [{**e, "left_t": t} if e["left_t"] is None else e for e in document["history"]]
            ended = MissionPublic(
                **{
                    **document,
                    "state": "Failed",
                    "active_states": ["Failed"],
                    "history": [*history, {"state": "Failed", "entered_t": t, "left_t": None}],
                    "error": INTERRUPTED,
                }
            )
            self.db.save_mission(ended.model_dump(mode="json"), t=t)
            self.db.record_transition(ended.id, "Failed", t)
            self.interrupted.append(ended)
