# One image for every Python service of the distributed shape (docker-compose.yml); the service's
# command picks the role. Installs from the same pins as `make`.
FROM python:3.11-slim
WORKDIR /app
COPY pyproject.toml requirements.lock README.md ./
COPY vessel vessel
COPY maps maps
COPY sim sim
COPY navigation navigation
COPY control control
COPY planners planners
COPY missions missions
COPY bus bus
COPY backend backend
RUN pip install --no-cache-dir -c requirements.lock .
ENV FERRY_DATA_DIR=/data
