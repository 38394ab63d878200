"""CasADi's symbolic core, one thread at a time: the SYMBOLIC lock and built_once for shared solvers.

    SYMBOLIC                  held to build expressions, Functions or solvers, and for an Opti's solve
    built_once(build)         functools.cache for a solver builder, building under SYMBOLIC (a built
                              one is handed out without it)

CasADi's expression nodes are reference-counted without atomics (the pip build leaves
WITH_THREADSAFE_SYMBOLICS off), so two threads building at once corrupt the heap. That was issue 16's
SIGSEGV: two concurrent transit plans each built their own copy of a size class's solver (functools.cache
lets both threads in) and crashed libcasadi in Opti.solve in 3 of 4 tries. A transit solve holds SYMBOLIC
throughout: its deadline callback is Python, handed CasADi matrices every iteration (and a transit plan
from its solvers' look-up to its last solve, so that a wait for a build counts as its build time). A
built nlpsol's numeric solve needs only its own lock (its warm start and stats are per solver):
planners.nlp.Nlp keeps one.
"""

from __future__ import annotations

import functools
import threading
from collections.abc import Callable
from typing import TypeVar

T = TypeVar("T")

SYMBOLIC = threading.RLock()
"""Reentrant: a builder may build another shared solver (or a cached Function) inside its own build."""


def built_once(build: Callable[..., T]) -> Callable[..., T]:
    """`build(*key)` called once per key, under SYMBOLIC, and its solver shared from then on."""
    built: dict[tuple, T] = {}

    @functools.wraps(build)
    def shared(*key) -> T:
        if key in built:  # built: no wait for SYMBOLIC, which another build may hold for seconds
            return built[key]
        with SYMBOLIC:
            if key not in built:
                built[key] = build(*key)
            return built[key]

    return shared
