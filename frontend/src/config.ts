/** The console's constants: the vessel's from vessel/params.yaml (cited there), the rest choices. */

/** Hull length and beam, m (thesis Table 2.1, as vessel/params.yaml). */
export const VESSEL_LENGTH_M = 5.0;
export const VESSEL_BEAM_M = 2.8;
/** Per-thruster force limit, N (Pedersen 2019, as vessel/params.yaml `force_max`). */
export const THRUSTER_FORCE_MAX_N = 500;
/** Manual-control authority (Paper F's |X|, |Y| <= 1000 N, |N| <= 1800 N m, as vessel/params.yaml). */
export const MANUAL_MAX = { surge_n: 1000, sway_n: 1000, yaw_nm: 1800 };

/** Choice: the track keeps this many points, a point per 0.5 m moved (about 1.5 km). */
export const TRACK_POINTS = 3000;
export const TRACK_STEP_M = 0.5;
/**
 * Choice: a move between two drawn poses longer than 20 m plus 5 m/s of the sim time between them
 * is a jump no hull makes (milliAmpere makes about 2 m/s): a reset of the simulator. Counted in sim
 * time, as at a time scale of 10 a page drawing a few frames a second sees the vessel 10 m apart.
 */
export const TRACK_JUMP_M = 20;
export const TRACK_JUMP_SPEED_M_S = 5;
/** Choice: traffic course vectors show where a target is in this many seconds. */
export const COURSE_VECTOR_S = 60;
/** Choice: the velocity plots show the last 2 minutes. */
export const PLOT_WINDOW_S = 120;
/**
 * Choice: manual commands are re-sent at 5 Hz, each acting for 0.5 s of wall time (dead-man), so
 * one lost command does not stutter the thrust. The API counts hold_s in vessel time, so the
 * console scales it by the simulator's time scale.
 */
export const MANUAL_PERIOD_MS = 200;
export const MANUAL_HOLD_WALL_S = 0.5;
/**
 * Choice: the console pings over the telemetry WebSocket twice a second, so the round trip it shows
 * is at most half a second old; a ping left unanswered counts from when it was sent, so a stall
 * shows at once whatever the period. The header's link figures are redrawn four times a second.
 */
export const PING_PERIOD_MS = 500;
export const LINK_SHOW_PERIOD_MS = 250;
/** Choice: safe mode is entered by holding its button this long. */
export const SAFE_MODE_HOLD_MS = 1200;
/**
 * The simulator's limits, as the backend validates them (backend/api/schemas.py WindPublic,
 * TargetCreate; sim/config.py MIN_TIME_SCALE, MAX_TIME_SCALE): the console refuses a value outside
 * them with its own sentence before sending anything.
 */
export const SIM_LIMITS = {
  timeScale: [0.01, 1000],
  windSpeed: [0, 40],
  gustStd: [0, 20],
  targetSpeed: [0, 30],
} as const satisfies Record<string, readonly [number, number]>;
/** Choice: a two-step confirmation (re-arm, taking control from another console) waits this long for the second press. */
export const CONFIRM_MS = 4000;
/**
 * Choice: while it holds control, the console renews its lease every 3 s, a third of the backend's
 * 10 s lease (backend/core/config.py CONTROL_LEASE_S), and reads who holds it as often otherwise.
 */
export const CONTROL_RENEW_MS = 3000;
