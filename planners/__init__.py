"""Pure planners: typed problems in, typed results out; no I/O, no sim/."""
