# The distributed shape (ARCHITECTURE.md "Runtime shapes"): a Zenoh router, per vessel a simulator
# and the navigation observer and DP node that would run aboard, and the backend, each a Zenoh
# client of the router. The same topology as `make run`, whose supervisor (backend/run.py) is the
# router and starts the same commands as child processes. A fleet grows by adding `sim-<vessel>`,
# `navigation-<vessel>` and `control-<vessel>` services (key expressions carry the vessel id).
#
#   FERRY_OPERATOR_TOKEN=... FERRY_OBSERVER_TOKEN=... docker compose up
#
# The backend binds 0.0.0.0 inside its container, so it refuses to start without both tokens.

x-ferry-client: &ferry-client
  build: .
  image: ferry:latest
  restart: unless-stopped
  depends_on: [zenohd]
  environment: &client-env
    FERRY_ZENOH_MODE: client
    FERRY_ZENOH_CONNECT: tcp/zenohd:7447

services:
  zenohd:
    image: eclipse/zenoh:1.10.2
    restart: unless-stopped
    command: ["--listen", "tcp/0.0.0.0:7447", "--no-multicast-scouting"]
    ports: ["7447:7447"]

  sim-milliampere:
    <<: *ferry-client
    command: ["python", "-m", "sim", "--vessel", "milliampere", "--time-scale", "1",
              "--north", "24", "--east", "31", "--heading-deg", "-80"]
    environment:
      <<: *client-env
      FERRY_MAP: ${FERRY_MAP:-brattora}

  navigation-milliampere:
    <<: *ferry-client
    command: ["python", "-m", "navigation", "--vessel", "milliampere"]

  control-milliampere:
    <<: *ferry-client
    command: ["python", "-m", "control", "--vessel", "milliampere"]

  backend:
    <<: *ferry-client
    depends_on: [zenohd, sim-milliampere, navigation-milliampere, control-milliampere]
    command: ["python", "-m", "backend.serve"]
    environment:
      <<: *client-env
      FERRY_HOST: 0.0.0.0
      FERRY_PORT: "8000"
      FERRY_MAP: ${FERRY_MAP:-brattora}
      FERRY_OPERATOR_TOKEN: ${FERRY_OPERATOR_TOKEN:?set FERRY_OPERATOR_TOKEN}
      FERRY_OBSERVER_TOKEN: ${FERRY_OBSERVER_TOKEN:?set FERRY_OBSERVER_TOKEN}
      FERRY_DATA_DIR: /data
      FERRY_LINK_ACTION: ${FERRY_LINK_ACTION:-continue}
      FERRY_PREBUILD_PLANNERS: ${FERRY_PREBUILD_PLANNERS:-true}
    ports: ["8000:8000", "8080:8080"]
    volumes: ["ferry-data:/data"]

volumes:
  ferry-data:
