# Image for docker-compose.yml: the API and the workers run the same code.
FROM node:20-bookworm-slim AS console
WORKDIR /src
COPY frontend/package.json frontend/package-lock.json frontend/
RUN cd frontend && npm ci --no-audit --no-fund
COPY frontend frontend
RUN cd frontend && npm run generate && npm run build

FROM python:3.11-slim-bookworm
WORKDIR /srv
COPY requirements.lock pyproject.toml ./
RUN pip install --no-cache-dir -r requirements.lock
COPY app app
COPY migrations migrations
COPY seed_data seed_data
RUN pip install --no-cache-dir --no-deps -e .
COPY --from=console /src/frontend/dist frontend/dist
RUN useradd --system --uid 10001 eyewitness && mkdir -p var && chown eyewitness var
USER eyewitness
EXPOSE 8000
