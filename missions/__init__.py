"""Missions: the crossing state machine, waypoint missions, safe mode and watchdogs (issue 7)."""
