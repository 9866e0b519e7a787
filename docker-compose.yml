# Deployed shape: PostgreSQL, the API (migrates, then serves) and any number of sketch workers.
#   cp deploy.env.example deploy.env   # then edit the secrets in it
#   docker compose --env-file deploy.env up --scale worker=3
# No secret lives in this file: every one comes from deploy.env (never committed).
x-app: &app
  build: .
  image: eyewitness:latest
  env_file: deploy.env
  environment:
    DATABASE_URL: postgresql+psycopg://${POSTGRES_USER}:${POSTGRES_PASSWORD}@db:5432/${POSTGRES_DB}
    EYEWITNESS_ENVIRONMENT: production
    EYEWITNESS_EMBEDDED_WORKER: "false"
  depends_on:
    db:
      condition: service_healthy
  restart: unless-stopped

services:
  db:
    image: postgres:15
    environment:
      POSTGRES_USER: ${POSTGRES_USER}
      POSTGRES_PASSWORD: ${POSTGRES_PASSWORD}
      POSTGRES_DB: ${POSTGRES_DB}
    volumes:
      - pgdata:/var/lib/postgresql/data
    healthcheck:
      test: ["CMD-SHELL", "pg_isready -U $${POSTGRES_USER} -d $${POSTGRES_DB}"]
      interval: 5s
      timeout: 3s
      retries: 20
    restart: unless-stopped

  api:
    <<: *app
    command: sh -c "python -m app migrate && python -m app serve --host 0.0.0.0 --port 8000"
    ports:
      - "${API_PORT:-8000}:8000"
    healthcheck:
      test: ["CMD", "python", "-c", "import urllib.request,sys; sys.exit(urllib.request.urlopen('http://127.0.0.1:8000/api/health').status != 200)"]
      interval: 10s
      timeout: 5s
      retries: 6

  worker:
    <<: *app
    command: python -m app worker --threads 1
    depends_on:
      api:
        condition: service_healthy
    healthcheck:
      test: ["CMD", "python", "-c", "from app.db import get_engine; get_engine().connect().close()"]
      interval: 30s
      timeout: 5s
      retries: 3

volumes:
  pgdata:
