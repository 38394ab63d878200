"""Pure planners: typed problems in, typed results out; no I/O, no sim/."""

import os

# Every planner's Ipopt solves through MUMPS with the OpenBLAS bundled in casadi, which reads this when the
# first solver loads it (so here, before any planner module builds one). Its threads speed nothing up on
# these small blocks but spin: on 2 shared cores a transit solve took 1.5x the CPU and 1.9x the wall time
# of a one-thread solve (transit 1, 82 iterations). A caller's own setting wins.
os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")
