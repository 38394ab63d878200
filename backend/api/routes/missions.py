"""Missions (CONTRACT.md): create a crossing (explicit poses or `to_berth`) or a waypoint mission,
start it, abort it, read it. Every refusal is one sentence; a refused command changes nothing."""

from __future__ import annotations

from collections.abc import Callable
from pathlib import Path
from typing import Annotated, Any

from fastapi import APIRouter, Depends, HTTPException, status
from fastapi.responses import FileResponse

from backend.api.deps import ClientDep, CurrentObserver, CurrentOperator, Role, ServicesDep
from backend.api.schemas import MissionCreate, MissionPublic, MissionReplay, MissionsPublic, Pose
from backend.archive import TERMINAL
from backend.replay import ALARMS_LOOKED_AT, replay
from backend.services import Services
from backend.views import mission_public
from missions.mission import Mission
from missions.phases import Refusal
from missions.runner import MissionRunner, UnknownVessel

router = APIRouter(prefix="/missions", tags=["missions"])

NOT_FOUND: dict[int | str, dict[str, Any]] = {404: {"description": "Unknown mission"}}


def _eta(pose: Pose) -> tuple[float, float, float]:
    return pose.north, pose.east, pose.psi


def _not_found(mission_id: str) -> str:
    return f"There is no mission '{mission_id}'; GET /api/v1/missions lists them."


def _mission(runner: MissionRunner, mission_id: str) -> Mission:
    mission = runner.mission(mission_id)
    if mission is None:
        raise HTTPException(status.HTTP_404_NOT_FOUND, _not_found(mission_id))
    return mission


@router.post(
    "",
    response_model=MissionPublic,
    status_code=status.HTTP_201_CREATED,
    responses={404: {"description": "Unknown vessel"}, 422: {"description": "Poses or berth unusable"}},
)
def create_mission(
    body: MissionCreate, services: ServicesDep, _role: CurrentOperator, client: ClientDep = None
) -> MissionPublic:
    """A crossing (Paper H: undock, transit, dock) or a waypoint mission, in state Ready."""
    runner = services.runner
    services.authority.require(body.vessel, client)  # ControlRefused: 409 (api/errors.py)
    try:
        if body.kind == "waypoints":
            assert body.waypoints is not None  # MissionCreate's validator
            mission = runner.create_waypoints(body.vessel, [_eta(p) for p in body.waypoints])
        elif body.to_berth is not None:
            mission = runner.create_to_berth(body.vessel, body.to_berth)
        else:
            poses = body.poses
            assert poses is not None  # MissionCreate's validator: a crossing gives to_berth or poses
            mission = runner.create_crossing(
                body.vessel, _eta(poses.undock), [_eta(p) for p in poses.transit], _eta(poses.dock)
            )
    except UnknownVessel as error:
        raise HTTPException(status.HTTP_404_NOT_FOUND, str(error)) from error
    except ValueError as error:
        raise HTTPException(status.HTTP_422_UNPROCESSABLE_CONTENT, str(error)) from error
    services.archive.keep(mission)
    return mission_public(mission, runner)


@router.get("", response_model=MissionsPublic)
def list_missions(services: ServicesDep, _role: CurrentObserver) -> MissionsPublic:
    """Newest first: this run's missions, then those kept from earlier runs of the backend."""
    data = [mission_public(m, services.runner) for m in reversed(services.runner.missions())]
    live = {m.id for m in data}
    data += [m for m in services.archive.archived() if m.id not in live]
    return MissionsPublic(data=data, count=len(data))


@router.get("/{mission_id}", response_model=MissionPublic, responses=NOT_FOUND)
def get_mission(mission_id: str, services: ServicesDep, _role: CurrentObserver) -> MissionPublic:
    mission = services.runner.mission(mission_id)
    if mission is not None:
        return mission_public(mission, services.runner)
    archived = next((m for m in services.archive.archived() if m.id == mission_id), None)
    if archived is None:
        raise HTTPException(status.HTTP_404_NOT_FOUND, _not_found(mission_id))
    return archived


@router.get(
    "/{mission_id}/recording",
    response_class=FileResponse,
    responses={**NOT_FOUND, 200: {"content": {"application/octet-stream": {}}, "description": "The MCAP file"}},
)
def get_recording(mission_id: str, services: ServicesDep, _role: CurrentObserver) -> FileResponse:
    """The mission's bus traffic as MCAP (JSON messages with JSON schemas), for replay or Foxglove."""
    path = _recording(services, mission_id)
    return FileResponse(path, media_type="application/octet-stream", filename=f"mission-{mission_id}.mcap")


@router.get(
    "/{mission_id}/replay",
    response_model=MissionReplay,
    responses={**NOT_FOUND, 409: {"description": "The mission has not ended"}},
)
def get_replay(mission_id: str, services: ServicesDep, role: CurrentObserver) -> MissionReplay:
    """A mission that has ended, from its recording: track, plans, states, events and alarms on one
    time line, for the console to play back (docs/recordings.md). The live vessel is not touched."""
    mission = get_mission(mission_id, services, role)
    if mission.state not in TERMINAL:
        raise HTTPException(
            status.HTTP_409_CONFLICT, f"Mission '{mission_id}' is {mission.state}; it can be replayed once it ends."
        )
    path = _recording(services, mission_id)
    return replay(path, mission, services.alarms.history(mission.vessel, ALARMS_LOOKED_AT))


def _recording(services: Services, mission_id: str) -> Path:
    path = services.archive.recording_path(mission_id)
    if not path.is_file():
        raise HTTPException(
            status.HTTP_404_NOT_FOUND, f"Mission '{mission_id}' has no recording; a mission is recorded from its start."
        )
    return path


async def _mission_commander(
    mission_id: str, services: ServicesDep, role: CurrentOperator, client: ClientDep = None
) -> Role:
    """An operator whose client may command the mission's vessel now (an unknown mission: 404 later)."""
    mission = services.runner.mission(mission_id)
    if mission is not None:
        services.authority.require(mission.vessel, client)  # ControlRefused: 409 (api/errors.py)
    return role


MissionCommander = Annotated[Role, Depends(_mission_commander)]


@router.post(
    "/{mission_id}/start",
    response_model=MissionPublic,
    responses={**NOT_FOUND, 409: {"description": "Not startable now; the detail says why"}},
)
def start_mission(mission_id: str, services: ServicesDep, _role: MissionCommander) -> MissionPublic:
    return _command(services.runner, mission_id, services.runner.start)


@router.post(
    "/{mission_id}/abort", response_model=MissionPublic, responses={**NOT_FOUND, 409: {"description": "Already ended"}}
)
def abort_mission(mission_id: str, services: ServicesDep, _role: MissionCommander) -> MissionPublic:
    """The mission fails with 'Aborted by the operator.'; the vessel stops and holds position (idle)."""
    return _command(services.runner, mission_id, services.runner.abort)


@router.post(
    "/{mission_id}/resume",
    response_model=MissionPublic,
    responses={**NOT_FOUND, 409: {"description": "Not on Hold, or a condition still holds it; the detail says which"}},
)
def resume_mission(mission_id: str, services: ServicesDep, _role: MissionCommander) -> MissionPublic:
    """End a Hold (docs/fault-responses.md): the interrupted phase is replanned from where the vessel
    held and goes on. A Hold for a lost operator link ends only so."""
    return _command(services.runner, mission_id, services.runner.resume)


def _command(runner: MissionRunner, mission_id: str, command: Callable[[str], Refusal | None]) -> MissionPublic:
    mission = _mission(runner, mission_id)
    refusal = command(mission_id)
    if refusal is not None:
        raise HTTPException(status.HTTP_409_CONFLICT, refusal.reason)
    return mission_public(mission, runner)
