# Scale-out: the API, Celery workers on Redis, PostgreSQL. (Not run in this project's CI,
# which has no Docker engine; tests/app/test_compose.py checks it names only real settings.)
x-probepath-env: &probepath-env
  PROBEPATH_DATABASE_URL: postgresql+psycopg://probepath:probepath@postgres:5432/probepath
  PROBEPATH_RUNNER: celery
  PROBEPATH_BROKER_URL: redis://redis:6379/0
  PROBEPATH_DATA_DIR: /data
  PROBEPATH_HOST: 0.0.0.0
  PROBEPATH_PORT: "8000"
  # without keys the API listens on the container's loopback only (unreachable through the
  # port): `docker compose up` refuses to start until they are set (`probepath hash-key KEY`)
  PROBEPATH_API_KEYS: ${PROBEPATH_API_KEYS:?set PROBEPATH_API_KEYS to tenant:sha256hex entries}

services:
  postgres:
    image: postgres:16
    environment:
      POSTGRES_USER: probepath
      POSTGRES_PASSWORD: probepath
      POSTGRES_DB: probepath
    volumes: [pgdata:/var/lib/postgresql/data]
    healthcheck:
      test: ["CMD-SHELL", "pg_isready -U probepath"]
      interval: 5s
      retries: 10

  redis:
    image: redis:7
    healthcheck:
      test: ["CMD", "redis-cli", "ping"]
      interval: 5s
      retries: 10

  migrate:
    build: .
    command: ["probepath", "migrate"]
    environment: *probepath-env
    depends_on:
      postgres: {condition: service_healthy}

  api:
    build: .
    command: ["probepath", "serve"]
    environment: *probepath-env
    ports: ["8000:8000"]
    volumes: [data:/data]
    depends_on:
      migrate: {condition: service_completed_successfully}
      redis: {condition: service_healthy}
    healthcheck:
      test: ["CMD", "python", "-c", "import urllib.request; urllib.request.urlopen('http://127.0.0.1:8000/readyz')"]
      interval: 10s
      retries: 6

  worker:
    build: .
    command: ["probepath", "worker"]
    environment: *probepath-env
    volumes: [data:/data]
    depends_on:
      migrate: {condition: service_completed_successfully}
      redis: {condition: service_healthy}

volumes:
  pgdata:
  data:
