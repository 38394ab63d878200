/**
 * The console's composition root: sign in, load the vessel's harbour, build the map layers and the
 * panels, and feed them from the telemetry stream. What the operator does goes to the backend
 * through VesselCommands; what is shown comes from telemetry or the API's answers.
 */

import "leaflet/dist/leaflet.css";
import "uplot/dist/uPlot.min.css";
import "./style.css";

import { type ApiClient, type VesselState, createApi, unwrap } from "./api/client";
import { VesselCommands } from "./api/commands";
import { SimControls } from "./api/sim";
import { TokenStore, askForToken } from "./auth";
import { consoleId } from "./control";
import { type LatLon, type NedPose, degToRad, originOf, radToDeg } from "./geometry";
import { type HarbourGeoJson, berthsOf, drawHarbour } from "./map/harbour";
import { FollowControl } from "./map/follow";
import { LidarLayer, OBSTACLE_POINTS } from "./map/lidar";
import { PlanLayer } from "./map/plan";
import { ReplayLayer } from "./map/replay";
import { TrafficLayer } from "./map/traffic";
import { VesselLayer } from "./map/vessel";
import { MapView } from "./map/view";
import { WaypointLayer } from "./map/waypoints";
import type { Mission } from "./messages";
import { hasEnded, legsSailed } from "./missionStates";
import { AlarmBoard } from "./panels/alarms";
import { ControlPanel } from "./panels/control";
import { EventList } from "./panels/events";
import { MissionPanel } from "./panels/mission";
import { PlanPanel } from "./panels/plan";
import { ReplayPanel } from "./panels/replay";
import { SafeModeControl } from "./panels/safeMode";
import { SimulatorPanel } from "./panels/simulator";
import { HealthIndicator } from "./panels/health";
import { StatusBar } from "./panels/status";
import { ThrusterPanel, WindPanel } from "./panels/thrusters";
import { VelocityPlot } from "./panels/velocityPlot";
import { chooseVessel, showVesselChoice } from "./panels/vesselSelector";
import { LINK_SHOW_PERIOD_MS, PING_PERIOD_MS } from "./config";
import { type LinkLimits, LinkMeter, linkFields, manualRefusal } from "./link";
import { Route } from "./route";
import { TelemetrySocket } from "./telemetry";
import { Notice, attempt } from "./ui/notice";

const $ = <T extends HTMLElement = HTMLElement>(selector: string) => document.querySelector<T>(selector)!;

const toPose = (p: NedPose) => ({ north: p.north, east: p.east, heading_deg: radToDeg(p.psi) });
const fromPose = (p: { north: number; east: number; heading_deg: number }): NedPose =>
  ({ north: p.north, east: p.east, psi: degToRad(p.heading_deg) });

/** Sign in until a token is accepted; returns the vessels the backend knows of. */
async function signIn(tokens: TokenStore, api: ApiClient, dialog: HTMLDialogElement): Promise<string[]> {
  let reason = "Enter the operator or observer token the backend printed at start.";
  for (;;) {
    if (!tokens.get()) tokens.set(await askForToken(dialog, reason));
    const { data, response } = await api.GET("/api/v1/vessels");
    if (response.ok && data) return data;
    tokens.clear();
    reason = response.status === 401 ? "That token was refused; check it and try again." : `The backend answered ${response.status}.`;
  }
}

/** The harbour map the backend runs: its id and its GeoJSON in WGS84. */
async function loadHarbour(api: ApiClient, id: string): Promise<{ id: string; geojson: HarbourGeoJson }> {
  const geojson = await unwrap(api.GET("/api/v1/maps/{map_id}", { params: { path: { map_id: id }, query: { frame: "wgs84" } } }));
  return { id, geojson: geojson as unknown as HarbourGeoJson };  // GeoJSON is checked by the map loader, not the schema
}

/** The map frame's origin, from the vessel's position given in both NED and WGS84. */
async function vesselOrigin(api: ApiClient, vessel: string): Promise<LatLon> {
  const { pose } = await unwrap(api.GET("/api/v1/vessels/{vessel_id}/state", { params: { path: { vessel_id: vessel } } }));
  return originOf({ lat: pose.lat ?? 0, lon: pose.lon ?? 0 }, pose);
}

/** The 3D view runs on its own port of this host; the link is there only when the view is on. */
function show3dLink(link: HTMLAnchorElement, port: number | null): void {
  link.hidden = port === null;
  if (port !== null) link.href = `${location.protocol}//${location.hostname}:${port}/`;
}

function telemetryUrl(vessel: string, token: string): string {
  const url = new URL("/api/v1/ws/telemetry", location.href);
  url.protocol = location.protocol === "https:" ? "wss:" : "ws:";
  url.search = new URLSearchParams({ vessel, token }).toString();
  return url.toString();
}

async function main(): Promise<void> {
  const tokens = new TokenStore();
  tokens.takeFromAddress();
  const notice = new Notice($("#notice"));
  const run = (action: () => Promise<void>) => void attempt(notice, action);
  const dialog = $<HTMLDialogElement>("#login");
  // A token refused mid-session (the backend restarted with new ones): sign in again and start
  // afresh, as nothing else can work until then. Before sign-in, signIn() handles refusals.
  let signedIn = false;
  const signInAgain = async (reason: string) => {
    if (!signedIn) return;
    signedIn = false;
    tokens.clear();
    tokens.set(await askForToken(dialog, reason));
    location.reload();
  };
  const me = consoleId();
  const api = createApi(() => tokens.get(), () => void signInAgain("The backend refused the token; enter a valid one."), me);

  const known = await signIn(tokens, api, dialog);
  signedIn = true;
  const vessel = chooseVessel(known, location.href);
  showVesselChoice($("#vessel-choice"), known, vessel);
  // Without its map the console still comes up, on an empty chart around the vessel: safe mode
  // and manual control must never hang on a drawing.
  let linkLimits: LinkLimits | null = null; // unknown: the backend alone judges the link
  const harbour = await unwrap(api.GET("/api/v1/health")).then((health) => {
    show3dLink($<HTMLAnchorElement>("#view-3d"), health.view_3d_port ?? null);
    linkLimits = health.link_limits ?? null;
    return loadHarbour(api, health.map);
  }).catch((error: Error) => {
    notice.error(`No harbour map: ${error.message} The chart is empty; every control still works.`);
    return null;
  });
  const commands = new VesselCommands(api, vessel, harbour?.id ?? null);
  const sim = new SimControls(api, vessel);

  // ---- map
  const view = new MapView($("#map"), harbour?.geojson.origin ?? (await vesselOrigin(api, vessel)));
  const berths = harbour ? berthsOf(harbour.geojson, view) : [];
  if (harbour) view.map.fitBounds(drawHarbour(view, harbour.geojson, berths), { padding: [10, 10] });
  const plans = new PlanLayer(view);
  const truth = new TrafficLayer(view, true); // the simulator's ground truth, faint, beneath
  const traffic = new TrafficLayer(view); // the ferry's AIS tracks, what it plans on
  const own = new VesselLayer(view);
  const replayed = new ReplayLayer(view);
  const lidar = new LidarLayer(view);
  const obstaclePoints = new LidarLayer(view, OBSTACLE_POINTS);
  const route = new Route();
  const waypoints = new WaypointLayer(view, route);
  const follow = new FollowControl(view);
  follow.addTo(view.map);

  // ---- panels
  let latest: VesselState | null = null;
  let missionId: string | null = null;
  const status = new StatusBar($("header.topbar"));
  const health = new HealthIndicator($("#vessel-health"));
  const missionPanel = new MissionPanel($("#mission-panel"));
  const events = new EventList($<HTMLOListElement>("ol.events"));
  const plot = new VelocityPlot($(".velocity-plot"));
  const thrusters = new ThrusterPanel($(".thrusters"));
  const wind = new WindPanel($(".wind"));
  let routeMission: string | null = null; // the waypoint mission sailing the drawn route
  const started = (id: string) => {
    missionId = id;
    notice.info(`Mission ${id} started.`);
  };
  const planPanel = new PlanPanel($("#plan-panel"), route, berths, () => latest?.pose ?? null, {
    startWaypoints: async (poses) => {
      started(routeMission = await commands.startMission({ kind: "waypoints", waypoints: poses.map(toPose) }));
    },
    startCrossing: async (berth) => started(await commands.startMission({ kind: "crossing", to_berth: berth.id })),
    previewTransit: async (goal) => {
      if (!latest) throw new Error("No vessel position yet: wait for telemetry.");
      const { north, east, heading_deg } = latest.pose; // a Pose: the API refuses lat/lon in a request
      const plan = await commands.previewTransit({ north, east, heading_deg }, toPose(goal));
      plans.showPreview(plan.points);
      return plan;
    },
    dropPreview: () => plans.showPreview([]),
    resume: async () => {
      if (missionId) await commands.resume(missionId);
    },
    abort: async () => {
      if (missionId) await commands.abort(missionId);
    },
  }, run);
  const link = new LinkMeter();
  const linkNow = () => link.reading(performance.now());
  const safeMode = new SafeModeControl($("header.topbar"), $("#manual-panel"), {
    enterSafeMode: () => commands.enterSafeMode("operator pressed safe mode"),
    // A real vessel (no simulator) lives in real time.
    timeScale: async () => (await sim.available())?.time_scale ?? 1,
    sendManual: (command) => commands.manual({ ...command, ...linkFields(linkNow()) }),
    manualRefusal: () => manualRefusal(linkNow(), linkLimits),
    rearm: () => commands.rearm(),
  }, run);

  const showMission = (mission: Mission) => {
    missionPanel.show(mission);
    plans.showActive(mission.plan?.points ?? []);
    // While it sails the route, the route shows the waypoints reached; once it ends, a plan again.
    if (mission.id === routeMission) {
      const ended = hasEnded(mission);
      if (ended) routeMission = null;
      route.setReached(ended ? 0 : legsSailed(mission));
    }
  };
  // State comes at 10 Hz and may come in bursts after a stall: it is drawn once per animation
  // frame, the newest only, so the page never works for a picture nobody will see.
  let frame = 0;
  const onState = (state: VesselState) => {
    latest = state;
    plot.add(state);
    if (!frame) frame = requestAnimationFrame(() => {
      frame = 0;
      if (latest) showState(latest);
    });
  };
  const showState = (state: VesselState) => {
    own.update(fromPose(state.pose), state.t);
    follow.update(state.pose);
    waypoints.setVessel(state.pose);
    thrusters.update(state.thrusters);
    wind.update(state.wind);
    status.showState(state);
    safeMode.setMode(state.mode);
    // A mission met for the first time (started elsewhere, or before this page) is read once;
    // `mission` messages keep it current from then on.
    if (state.mission && state.mission.id !== missionId) {
      const id = (missionId = state.mission.id);
      commands.mission(id).then((m) => id === missionId && showMission(m), () => undefined);
    }
    planPanel.setMissionActive(state.mode === "auto", state.mission?.state === "Hold");
  };

  const recent = await unwrap(api.GET("/api/v1/events", { params: { query: { vessel, limit: 30 } } }));
  [...recent].reverse().forEach((event) => events.add(event));

  // ---- alarms: an observer's console shows them without an acknowledge button
  const role = await unwrap(api.GET("/api/v1/whoami")).then((me) => me.role, () => "observer");
  const alarms = new AlarmBoard($("#alarm-bar"), $<HTMLOListElement>("ol.alarm-history"), $<HTMLInputElement>("input[name=alarm-sound]"), {
    acknowledge: role === "operator" ? (alarm) => commands.acknowledgeAlarm(alarm.id) : null,
    run,
  });
  new ControlPanel($("#control"), me, {
    control: () => commands.control(),
    take: (force) => commands.takeControl(me, force),
    release: () => commands.releaseControl(),
    lost: (text) => notice.error(text),
  }, run, role === "operator");
  // Those not cleared come on the telemetry stream as well: the history must not stop the console.
  run(async () => (await commands.alarms()).forEach((alarm) => alarms.show(alarm)));
  // The bar above the map grows and shrinks with the alarms: the map must learn its new size.
  new ResizeObserver(() => view.map.invalidateSize()).observe($("#map"));

  // ---- replay of a past mission, on its own layer under the map
  const replay = new ReplayPanel(
    $<HTMLButtonElement>("#mission-panel .past-toggle"), $<HTMLOListElement>("#past-missions"), $("#replay-bar"), replayed, commands, run,
  );

  // ---- simulator: its panel only where one answers; the vessel is real where none does
  const simPanel = new SimulatorPanel($("#sim-panel"), sim, view, berths, role === "operator", run);
  run(async () => {
    const clock = await sim.available();
    if (clock) simPanel.open(clock);
  });

  const telemetry = new TelemetrySocket(() => telemetryUrl(vessel, tokens.get() ?? ""), {
    state: (state) => {
      link.stateArrived(performance.now());
      onState(state);
    },
    pong: (pong) => link.pong(pong.client_t, performance.now()),
    event: (event) => events.add(event),
    mission: showMission,
    plan: (plan) => plans.showActive(plan.points),
    lidar: (scan) => lidar.show(scan.points),
    obstacles: (message) => obstaclePoints.show(message.points),
    traffic: (message) => {
      truth.show(message.targets);
      simPanel.showTraffic(message.targets);
    },
    tracks: (message) => traffic.show(message.tracks),
    situations: (message) => traffic.setSituations(message.targets),
    convex_set: (set) => latest && plans.showConvexSet(set, latest.pose),
    health: (message) => health.show(message),
    alarm: (message) => alarms.show(message),
  }, (connection) => {
    status.showLink(connection);
    if (connection.kind === "connecting") link.reset();
    if (connection.kind === "refused") void signInAgain(`The telemetry stream refused the token: ${connection.reason}`);
  });
  telemetry.open();
  window.setInterval(() => {
    const ping = LinkMeter.ping(performance.now());
    if (telemetry.send(ping)) link.sent(ping);
  }, PING_PERIOD_MS);
  window.setInterval(() => status.showLinkHealth(linkNow(), linkLimits), LINK_SHOW_PERIOD_MS);

  // The browser tests read the map and layers through this handle.
  Object.assign(window, { ferryConsole: { map: view.map, frame: view.frame, lidar, obstaclePoints, replay } });
}

void main();
