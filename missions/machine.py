"""The crossing as pytransitions data: Paper H Fig. 4 as a hierarchical machine with parallel regions.

    mission_states(legs), mission_transitions()   the declaration (lists and dicts, no code)
    build(model, legs) -> Machine                 a HierarchicalMachine; the model's `admit` guards every phase switch
    api_names(machine_states, legs) -> list[str]  active leaves as CONTRACT.md names, main phase first
    describe(machine, model, legs) -> dict        states, transitions and active states, for the console
    all_transitions(machine) -> list[dict]        every declared transition as {trigger, source, dest}

For Paper H's trial (legs Undock, Transit1, Reorient, Transit2, Dock) the declaration reads

    crossing (parallel)
      faults:    clear <-> hold     (a monitor's condition holds the vessel; missions.responses)
      traffic:   clear <-> waiting  (Undock, Reorient, Dock wait for a boat in their way; missions.lookout)
      phase:     ready -> undock -> transit_1 -> reorient -> transit_2 -> dock -> finished
                 undock -blocked-> connect -> transit_1          (Paper H Fig. 8's alternative branch)
      planning:  idle -> plan_transit_1 -> plan_transit_2 -> planned   (runs while the vessel undocks)
      watchdogs: nav_ok <-> nav_lost
    safe_mode   from every state, one transition declared once
    failed      from anywhere in the crossing: a phase's failure, an abort, or a re-arm from safe mode

Undock, dock and Fig. 8's connection are one docking sub-machine (plan -> track -> done) reused
through `remap`, its `done` mapped to the state after it. The transit's wait for its plan is the join of Paper H's
orthogonal regions: Transit's entry refuses until the plan is in (missions.phases).
"""

from __future__ import annotations

import logging

from transitions.extensions.nesting import HierarchicalMachine, NestedState

from missions.legs import Leg, LegKind

ADMIT = "admit"
"""The model's condition on every switch between phases: the new phase's enter() (transactional)."""

DOCKING = {
    "initial": "plan",
    "children": ["plan", "track", "done"],
    "transitions": [
        ["solved", "plan", "track"],
        {"trigger": "arrived", "source": "track", "dest": "done", "conditions": ADMIT},
    ],
}
"""Paper H: "use docking planner to move to [the] pose": wait for the first MPC plan, then track the replans."""

DOCKING_KINDS = (LegKind.UNDOCK, LegKind.DOCK)
TOP_LEVEL = {"safe_mode": "SafeMode", "failed": "Failed"}
PHASE_STATES = {"ready": "Ready", "finished": "Finished", "connect": "Connect"}
WATCHDOG_STATES = {"nav_lost": "NavLost"}
FAULT_STATES = {"hold": "Hold"}
"""The faults region comes first among the crossing's: a Hold is the mission's state, the phase it
interrupted the next of its active states."""
TRAFFIC_STATES = {"waiting": "WaitForTraffic"}
"""The traffic region comes next, so a wait for a boat is the state while no Hold is."""
INTERRUPTIONS = ("Hold", "WaitForTraffic")
"""The states that stop a phase where it is, the phase beneath still active."""


class _ReboundTrigger(logging.Filter):
    """pytransitions warns when it binds a trigger to the model a second time, as it does for the
    docking sub-machine's, declared in two scopes (Undock, Dock); the binding kept is the same one."""

    def filter(self, record: logging.LogRecord) -> bool:
        return not record.getMessage().startswith("Skip binding of")


logging.getLogger("transitions.core").addFilter(_ReboundTrigger())


class _State(NestedState):
    separator = "."  # state names such as 'transit_1' hold the default '_'


class Machine(HierarchicalMachine):
    state_cls = _State


def _joins_transit(legs: tuple[Leg, ...]) -> bool:
    """Fig. 8's branch applies where an undock is followed by a transit leg to join."""
    return len(legs) > 1 and legs[0].kind is LegKind.UNDOCK and legs[1].kind is LegKind.TRANSIT


def mission_states(legs: tuple[Leg, ...]) -> list:
    after = [leg.state for leg in legs[1:]] + ["finished"]
    phase: list[str | dict] = ["ready"]
    for k, (leg, next_state) in enumerate(zip(legs, after, strict=True)):
        phase.append(
            {"name": leg.state, **DOCKING, "remap": {"done": next_state}} if leg.kind in DOCKING_KINDS else leg.state
        )
        if k == 0 and _joins_transit(legs):
            phase.append({"name": "connect", **DOCKING, "remap": {"done": next_state}})
    phase.append("finished")
    plans = [leg.plan_state for leg in legs if leg.kind is LegKind.TRANSIT]
    return [
        {
            "name": "crossing",
            "on_exit": "leave_crossing",
            "parallel": [
                {
                    "name": "faults",
                    "initial": "clear",
                    "children": ["clear", "hold"],
                    "transitions": [["hold", "clear", "hold"], ["resume", "hold", "clear"]],
                },
                {
                    "name": "traffic",
                    "initial": "clear",
                    "children": ["clear", "waiting"],
                    "transitions": [["give_way", "clear", "waiting"], ["passed", "waiting", "clear"]],
                },
                {"name": "phase", "initial": "ready", "children": phase, "transitions": _phase_transitions(legs)},
                {
                    "name": "planning",
                    "initial": "idle",
                    "children": ["idle", *plans, "planned"],
                    "transitions": [
                        {"trigger": "start" if a == "idle" else "planned", "source": a, "dest": b, "conditions": ADMIT}
                        for a, b in zip(["idle", *plans], [*plans, "planned"], strict=True)
                    ],
                },
                {
                    "name": "watchdogs",
                    "initial": "nav_ok",
                    "children": ["nav_ok", "nav_lost"],
                    "transitions": [["nav_lost", "nav_ok", "nav_lost"], ["nav_restored", "nav_lost", "nav_ok"]],
                },
            ],
        },
        "safe_mode",
        "failed",
    ]


def _phase_transitions(legs: tuple[Leg, ...]) -> list:
    order = ["ready", *(leg.state for leg in legs), "finished"]
    arrived = [
        {"trigger": "arrived", "source": a, "dest": b, "conditions": ADMIT}
        for leg_a, a, b in zip((None, *legs), order, order[1:], strict=False)  # order runs one past the pairs
        if leg_a is None or leg_a.kind not in DOCKING_KINDS
    ]  # a docking leg's exit is its remap
    if _joins_transit(legs):
        arrived.append({"trigger": "blocked", "source": legs[0].state, "dest": "connect", "conditions": ADMIT})
    return arrived


def mission_transitions() -> list:
    return [
        ["safe_mode", "*", "safe_mode"],
        ["fail", "crossing", "failed"],
        ["abort", "crossing", "failed"],
        ["rearm", "safe_mode", "failed"],
    ]


def build(model, legs: tuple[Leg, ...]) -> Machine:
    return Machine(
        model=model,
        states=mission_states(legs),
        transitions=mission_transitions(),
        initial="crossing",
        send_event=True,
        auto_transitions=False,
    )


def api_names(machine_states, legs: tuple[Leg, ...]) -> list[str]:
    """CONTRACT.md names of the active leaves: a Hold, the phase (or top-level state), then any planning
    state and watchdog alarm; idle regions are not listed."""
    names = {leg.state: leg.name for leg in legs} | {leg.plan_state: leg.plan_name for leg in legs}
    names |= TOP_LEVEL | PHASE_STATES | WATCHDOG_STATES | FAULT_STATES | TRAFFIC_STATES
    leaves = machine_states if isinstance(machine_states, list) else [machine_states]
    return [
        names[path.split(".")[2] if path.startswith("crossing.") else path]
        for path in _flatten(leaves)
        if (path.split(".")[2] if path.startswith("crossing.") else path) in names
    ]


def _flatten(states) -> list[str]:
    flat = []
    for state in states:
        flat += _flatten(state) if isinstance(state, list) else [state]
    return flat


def describe(machine: Machine, model, legs: tuple[Leg, ...]) -> dict:
    """The machine as data for the console: every state path, every transition, the active leaves."""
    return {
        "states": machine.get_nested_state_names(),
        "transitions": all_transitions(machine),
        "active": _flatten([model.state]),
        "active_names": api_names(model.state, legs),
    }


def all_transitions(machine: Machine) -> list[dict]:
    """Every declared transition as {trigger, source, dest} with full state paths (each scope's events)."""
    found = []

    def visit(prefix: list[str], events: dict, states: dict) -> None:
        for event in events.values():
            for source, transitions in event.transitions.items():
                for t in transitions:
                    found.append(
                        {
                            "trigger": event.name,
                            "source": ".".join([*prefix, source]),
                            "dest": ".".join([*prefix, t.dest]),
                        }
                    )
        for name, state in states.items():
            visit([*prefix, name], state.events, state.states)

    visit([], machine.events, machine.states)
    return found
