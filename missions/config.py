"""Every value the missions choose, in one place. Paper H gives no tolerances, timeouts or failure
handling (its §VI lists them as open), so all of these are choices unless a citation says otherwise."""

from __future__ import annotations

import math
from dataclasses import dataclass


@dataclass(frozen=True)
class Tolerance:
    """Paper H's only guard: "the vessel's pose is measured at the planned values while standing
    still, within a specified tolerance". The numbers are ours."""

    position_m: float
    heading: float  # rad
    speed_m_s: float  # of (u, v)
    yaw_rate: float  # rad/s
    dwell_s: float  # held this long before the guard passes


AT_WAYPOINT = Tolerance(
    position_m=1.0, heading=math.radians(5.0), speed_m_s=0.1, yaw_rate=math.radians(1.0), dwell_s=2.0
)
"""Choice (issue 7's suggestion): switching poses (undock, transit, reorient)."""

DOCKED = Tolerance(position_m=0.2, heading=math.radians(2.0), speed_m_s=0.05, yaw_rate=math.radians(1.0), dwell_s=2.0)
"""Choice: alongside the quay, tighter than issue 6's acceptance (0.3 m, 3 deg, 0.05 m/s) so a
finished crossing meets it."""

LOCKSTEP_LATENCY_S = {"transit": 5.0, "docking": 0.1, "colav": 0.1}
"""Choice: at time scale 'max' a planner's result is taken this much sim time after it was asked
for (the clock waits if it is not ready), so accelerated runs are deterministic. Transit: issue 5's
goal per harbour leg; docking and collision avoidance: one control period."""

TRANSIT_DEADLINE_S = 60.0
"""Choice: wall seconds the transit planner is given: about twice Paper F's 31 s (issue 5 aims at
<= 5 s per Brattøra leg; on a loaded 2-core machine a leg has taken close to a minute)."""

DOCKING_DEADLINE_S = 30.0
"""Choice: wall seconds one docking replan may take before it counts as a timeout. The planner's own
Ipopt limit is 5 s of CPU (planners/docking/config.py); the first replan also builds the solver,
which has taken 8 s of wall time on a loaded 2-core machine."""

COLAV_DEADLINE_S = 10.0
"""Choice: wall seconds one collision-avoidance step may take before it counts as a timeout. A
mid-level iteration is at most five homotopy steps of 1 s of Ipopt CPU each (planners/colav/config.py;
p95 0.2 s is the goal), and the first step also builds the NLP."""

COLAV_FAILURES_MAX = 3
"""Choice: consecutive failed collision-avoidance steps (the last manoeuvre is tracked meanwhile)
after which the transit fails and the vessel holds."""

PLANNER_GRACE_S = 5.0
"""Choice: wall seconds past its deadline after which a planner that has not answered is taken
to have hung, and its result as a timeout."""

TRANSIT_BUILD_ALLOWANCE_S = 60.0
"""Choice: wall seconds a transit plan may also spend building its solvers before it is taken to have
hung: the planner does not count a first plan's build against its deadline (planners.transit.planner),
and the largest size class's two builds took 27 s on a loaded two-core machine."""

TRANSIT_RETRIES = 1
"""Choice: a transit plan that timed out or crashed is asked for once more before the mission fails;
an infeasible or invalid one is not (the same query gives the same answer)."""

DOCKING_FAILURES_MAX = 3
"""Choice: consecutive failed docking replans (the previous plan is tracked meanwhile) after which
the phase fails."""

BLOCKED_AFTER = 2
"""Choice: consecutive docking replans that cannot reach the undock pose (the goal refused, or a plan
that stops short while the vessel gets no nearer) after which Undock takes Paper H Fig. 8's branch."""

BLOCKED_PROGRESS_M = 1.0
"""Choice: a replan that stops short of the goal is progress if the vessel came this much nearer
since the last one (the MPC's convex set often does not reach a far goal yet)."""

JOIN_AHEAD_M = 30.0
"""Choice: Fig. 8's connection joins the transit trajectory this far along it from its start."""

NAV_LOST_AFTER_S = 1.0
"""Issue 7: navigation older than this is lost: the vessel holds and an event says so."""

NAV_LATENCY_S = 0.3
"""Choice: wall seconds navigation may come late at numeric time scales, so that it is lost only once
older than NAV_LOST_AFTER_S of sim time and this much wall time (bus.ticks.sim_seconds_at_least, as
control.config.REFERENCE_LATENCY_S does for references). Navigation is the observer's estimate
(navigation/), a hop after the sensors: at x10 one second of sim time is 0.1 s of wall time, and with
the vessel side, the API and the runner in one process on the loaded two-core machine a waypoint
mission (tests/api) lost it and found it again 15-20 times in one transit. In lockstep ('max', where
the runner waits for its instant's navigation) and at x1 and below the limit stays NAV_LOST_AFTER_S."""

NAV_LOST_FAIL_S = 30.0
"""Choice: navigation lost for this long fails the mission (the vessel keeps holding)."""

HOLD_FAIL_S = 120.0
"""Choice: sim seconds a Hold (missions.responses) may last before the mission fails, the vessel still
holding: long enough for a GNSS fix to recover or a squall to pass, short enough that passengers are
not kept at sea on a fault that stays."""

LOOKOUT_HORIZON_S = 60.0
"""Choice: sim seconds ahead a target's path is predicted by the look-out of Undock, Reorient and Dock
(missions.lookout): about a docking move's length, so a boat that will cross the berth approach while
the ferry is on it is waited for before the ferry sets off into its way."""

LOOKOUT_MARGIN_M = 5.0
"""Choice: how much wider than the footprint still to sweep the look-out keeps a target's hull: the
Rule 8 'ample time' at a quay, where neither can turn far; the COLAV's 10 m safety radius between
centres is about 2.5 m between hulls."""

TRAFFIC_CLEAR_S = 5.0
"""Choice: sim seconds no target may have entered the phase's footprint before a WaitForTraffic ends:
one AIS report period (sim.ais), so one noisy report does not start the phase into a boat's way."""

TRAFFIC_WAIT_FAIL_S = 300.0
"""Choice: sim seconds a WaitForTraffic may last before the mission fails, the vessel holding: a boat
that lies in the berth approach is for the operator to deal with."""

NAV_HOLD_AFTER_S = 8.0
"""Choice: sim seconds a navigation condition lasts before the crossing holds for it: the observer
coasts on the IMU through a brief GNSS outage or jump (issue 18 rides through 5 s jumps) and takes a
lasting offset for the truth after navigation.config.ACCEPT_AFTER_S (10 s), so the vessel stops
making way before then."""

PHASE_TIMEOUT_S = {"undock": 300.0, "dock": 300.0, "reorient": 180.0, "connect": 300.0}
"""Choice: sim seconds a phase may take to arrive before the mission fails (waiting after that for the
next phase to admit it, as for a transit's plan, does not count). A transit may take its planned
duration plus TRANSIT_TIMEOUT_MARGIN_S."""

TRANSIT_TIMEOUT_MARGIN_S = 120.0
"""Choice: slack over a transit trajectory's planned duration before the phase times out."""

TRANSIT_RAMP_S = 10.0
"""Choice: a transit that starts at its plan's start eases the plan's clock in over this much bus
time (missions.ramp), and ends half of it later: twice the 5.1 s an azimuth takes to turn half a
circle at its rate limit (35 deg/s, vessel/params.yaml), so the reference asks little while the
thrusters come round from wherever the hold before left them."""

REORIENT_YAW_RATE = math.radians(3.0)
"""Choice: mean yaw rate of a reorientation; its minimum-jerk peak is 1.875 times this, inside
Paper E's 5 deg/s limit."""

UNDOCK_CLEARANCE_M = 12.0
"""Choice (to_berth): the derived undock and approach poses keep at least this far from land: Paper
F's r_c = 10 m and a margin, kept on maps with a smaller r_c so that the docking phases do not
shorten (a 6 m sideways stand-in docking at Ravnkloa, twice as brisk, touched the quay)."""

STANDOFF_MARGIN_M = 2.0
"""Choice (to_berth): and at least the map's transit clearance r_c (planners.transit.map_clearance)
plus this, so that they are valid transit starts and goals with room for the search."""

STANDOFF_MAX_M = 60.0
"""Choice (to_berth): look at most this far out from a berth for a pose with that clearance."""

STATE_PUBLISH_PERIOD_S = 1.0
"""Choice: the runner repeats mission state and vessel mode on the bus this often (and on every
change), so a late subscriber learns them within a second."""

MANUAL_HOLD_S = 1.0
"""CONTRACT.md: a manual command acts for 1 s of vessel time unless it says otherwise."""

PARTICIPANT = "missions"
"""The runner's name in the lockstep (sim/clock.py)."""

JUMP_M, JUMP_RAD, JUMP_M_S = 0.05, math.radians(1.0), 0.05
"""Choice: a phase's setpoint this far (m, rad, m/s) from where the reference in use goes next
(its pose advanced one period at its velocity) is a jump, and is blended into (missions.continuity):
a few times what a trajectory sampled at 10 Hz moves off a straight line in one period."""
BLEND_SPEED_M_S, BLEND_YAW_RATE, BLEND_ACCEL_M_S2, BLEND_MIN_S = 0.2, math.radians(2.0), 0.05, 2.0
"""Choice: a blend lasts long enough that it closes the gap at no more than these mean rates (its
fading offset moves at most 1.5 times them), and at least BLEND_MIN_S: docking speeds, so that a
blend beside the quay is no faster than the docking plans."""

HULL_MARGIN_M = 0.5
"""Choice (missions.perception): a lidar return within the footprint grown by this much is the vessel
itself (deck, passengers, spray at the bow); 0.5 m is about a fender's reach, and less than the
docking's margins to a lidar point (planners.docking.config: 0.45 + 0.7 m)."""

PERSIST_CELL_M = 0.25
"""Choice (missions.perception): the cell in which a return must persist. A side of a static
obstacle keeps every cell it crosses hit while rays (0.2 deg apart) are closer than a cell, out to
70 m. A raindrop (a return at 0.5-5 m, uniform in range, along 2 % of the rays) lands in a given
cell just outside the hull in about 4 % of scans; with 0.5 m cells it would be four times as often."""

PERSIST_SCANS, PERSIST_HITS = 10, 8
"""Choice (missions.perception): a point is an obstacle if its cell held a return in 8 of the last 10
scans (1 s at the VLP-16's 10 Hz, Paper G Table 1): a rain cell at 4 % a scan does that once in
3e9 scans, while a side seen at the edge of two cells loses few of its points."""

PERCEIVED_PERIOD_S = 0.5
"""Choice: the runner says what its perception keeps (`ferry/{vessel}/lidar/obstacles`) twice a second, as
the console shows raw scans (backend.telemetry.LIDAR_EVERY)."""

ODOMETER_STEP_M = 0.5
"""Choice: a mission's distance sailed (missions.metrics) counts in steps of at least this, from the
last point counted: the navigation estimate's jitter while the vessel holds station would otherwise
add up as distance (12 m in two minutes of holding while a plan was made, in the deployment test)."""

# ---- monitors (missions.monitors): what a real vessel can observe of a fault (issue 19 item 2)

MONITOR_CLEAR_S = 2.0
"""Choice: a monitor's symptom must be gone this long before its condition is rectified, so that a
symptom at the edge of its bound does not raise and rectify an alarm at every sample."""

NAV_DWELL_S = 0.5
"""Choice: a navigation symptom (not valid, a GNSS quantity lost or rejected, a deviation above its
bound) raises after five 10 Hz estimates: longer than the observer's own three before it announces a
jump (navigation.config.ANNOUNCE_AFTER), so a chance rejection (p = 1e-4 a fix) raises nothing."""

NAV_POSITION_STD_M = 0.25
"""Choice: the position deviation, the estimate's (Nav.quality) or the receiver's own (GnssFix, GST),
above which navigation is degraded: an RTK fix gives centimetres (the filter ~0.01 m), a float
solution decimetres; a quarter of the metre of water a docking leaves
(navigation.config.VALID_POSITION_STD_M)."""

NAV_HEADING_STD = math.radians(1.0)
"""Choice: the same for the heading, rad: ten times a GNSS compass's 0.1 deg (sim.config)."""

ACTUATOR_LATENCY_S = 0.2
"""Choice: wall seconds an actuator command may take from the DP node to the thrusters at numeric
time scales, so a monitor takes any command of the last ACTUATOR_LATENCY_S x scale of sim time as
possibly the one in force: at x10 the DP node's commands have arrived up to 0.05 s of wall time
(0.45 s of sim time) late under load (sim.config.COMMAND_LATENCY_S), four times that here, as a
loaded machine (another suite beside an x10 run) raised a healthy azimuth at 0.1 s. In lockstep
('max') the command of an instant acts from that instant, and this is 0."""

COMMAND_FRESH_S = 0.3
"""Choice: an actuator command older than this (plus the latency at numeric time scales) at the
instant judged is not in force, and the actuator monitors judge nothing: the thruster driver stops
on its own timeout (0.5 s in the simulator, sim.config.COMMAND_TIMEOUT_S), and a pod idle for want
of commands (a DP node that hangs) is not a faulty pod; the DP node commands every 0.1 s."""

AZIMUTH_WINDOW_S = 0.4
"""Choice: sim seconds (plus the command latency) over which a pod's azimuth must have stood still
while every command was away from it for it not to follow: a healthy servo (a proportional loop of
gain 5 1/s, vessel/params.yaml) closes 86 % of an error in that time, or slews at 35 deg/s."""

AZIMUTH_ERROR_RAD = math.radians(1.5)
"""Choice: how far every command of the window must be from where the azimuth stands, which must
have moved less than half of it: three times the 0.5 deg jitter of DP's commands on noisy navigation.
On a straight leg a stuck pod's command drifts from it by about a degree a second, so the smaller
this, the sooner it is found there (Ravnkloa transit, measured: 3 deg 3.3 s, 2 deg 2.4 s, 1.5 deg 1.75 s); while
the vessel turns, its commands slew and any of these finds it within 0.6 s."""

THRUST_WINDOW_S = 1.0
"""Choice: sim seconds (plus the command latency) whose least commanded force a pod must deliver:
three of its propeller's 0.3 s time constants (vessel/params.yaml), after which a healthy pod gives
93 % of a step (f = k n|n|, n at 96 %)."""

THRUST_RATIO = 0.7
"""Choice: a pod that delivers less than this share of the least force commanded over the window
gives much less than commanded; a thrust_reduced of 0.5, or a lost pod, is well below it."""

THRUST_MIN_N = 5.0
"""Choice: only a commanded force of at least this is judged (1 % of the 500 N a pod gives): at less,
a pod at rest cannot be told from a lost one. Holding station in calm water a pod is asked for
10-30 N (measured at the start of a Ravnkloa transit), so a lost one is found there too."""

THRUST_DWELL_S = 0.3
"""Choice: a shortfall must last this long (three ActuatorState samples), so one late sample raises nothing."""

TRACKING_ERROR_M = 3.0
"""Choice: a position error (reference less navigation) above this is a tracking fault: about the
3.4 m Paper E's gains reached at transit speed (control.config.CRUISE_GAINS), which the cruise
gains bring well under."""

TRACKING_DWELL_S = 5.0
"""Choice: the error must last this long, so a gust or a replan's blend is not a fault."""

LIDAR_SILENT_S = 1.0
"""Choice: sim seconds without a lidar scan, once one has been heard, while a docking phase needs the
lidar (ten scans at the VLP-16's 10 Hz, Paper G Table 1); at numeric time scales never less than
LIDAR_LATENCY_S of wall time, as the simulator scans less often then (sim.config.LIDAR_MAX_WALL_RATE_HZ)."""

LIDAR_LATENCY_S = 0.15
"""Choice: wall seconds between scans the monitor allows at numeric time scales: three of the
simulator's wall-rate limit (20 a wall second), so at x10 silence is 1.5 s of sim time."""

WIND_LIMIT_M_S = 10.0
"""Choice: the mean wind above which milliAmpere does not sail (the thesis names no limit; its trials
saw 1-5 m/s): at 10 m/s abeam the wind load (vessel.wind, Blendermann) is about 500 N, half the
1000 N of sway the two pods give (Paper F's |Y| bound), leaving the other half for gusts and control."""

LINK_LOST_S = 10.0
"""Choice: wall seconds with no operator console connected, after one has been, before the link is
reported lost (a console reloading or a short Wi-Fi drop comes back within a few)."""
