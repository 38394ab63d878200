"""Command authority's lease and lock (backend/authority.py), on a fake clock."""

from __future__ import annotations

import threading

import pytest

from backend.authority import CommandAuthority, ControlRefused


def test_of_clients_taking_control_at_once_exactly_one_holds_it():
    authority = CommandAuthority(lease_s=10.0)
    start, taken, refused = threading.Barrier(16), [], []

    def take(client: str) -> None:
        start.wait()
        try:
            taken.append(authority.take("milliampere", client, "operator", force=False))
        except ControlRefused:
            refused.append(client)

    threads = [threading.Thread(target=take, args=(f"console-{i}",)) for i in range(16)]
    for thread in threads:
        thread.start()
    for thread in threads:
        thread.join()
    holder = authority.holder("milliampere")
    assert len(taken) == 1 and len(refused) == 15 and holder is not None and holder.client == taken[0].client


def test_a_lease_lapses_unrenewed_and_a_renewal_keeps_since():
    now = [0.0]
    authority = CommandAuthority(lease_s=10.0, clock=lambda: now[0])
    first = authority.take("milliampere", "a", "ann", force=False)
    now[0] = 9.0
    renewed = authority.take("milliampere", "a", "ann", force=False)
    assert renewed.since == first.since and authority.expires_in_s(renewed) == 10.0
    now[0] = 18.5
    with pytest.raises(ControlRefused):
        authority.require("milliampere", None)
    now[0] = 19.5
    assert authority.holder("milliampere") is None
    authority.require("milliampere", None)  # nobody holds it: a script commands
