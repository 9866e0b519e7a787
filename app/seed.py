"""Loads seed_data/ into an empty database: Table 3.3.12's 20 records, the synthetic population and its
training views (made by app.evaluation.witnesses, see seed_data/README.md), and first accounts for a new
install."""

from __future__ import annotations

import os
import secrets
from pathlib import Path

from sqlalchemy import func, select

from app.audit.service import Actor
from app.auth.models import User
from app.auth.service import create_user
from app.config import get_settings
from app.db import session_scope
from app.persons import service as persons
from app.persons.models import Person
from app.views import service as views

SYSTEM = Actor(None, "seed")
FILES = ("thesis_table_3_3_12.csv", "synthetic_persons.csv")
VIEW_FILES = ("synthetic_views.csv",)
ACCOUNTS = (("admin", "admin"), ("analyst", "analyst"), ("officer", "officer"))


def _initial_accounts(session, directory: Path) -> str:  # noqa: ANN001
    """A fresh install gets one account per role with random passwords, written to var/ (mode 600)."""
    if session.scalar(select(func.count(User.id))):
        return "accounts exist: none created"
    lines = []
    for username, role in ACCOUNTS:
        password = os.environ.get("EYEWITNESS_INITIAL_PASSWORD") or secrets.token_urlsafe(12)
        create_user(session, username, password, role, full_name=f"Initial {role}", actor=SYSTEM)
        lines.append(f"{username} / {password}  ({role})")
    directory.mkdir(parents=True, exist_ok=True)
    path = directory / "initial-credentials.txt"
    path.write_text("First accounts of this install (change the passwords):\n" + "\n".join(lines) + "\n")
    path.chmod(0o600)
    return f"created accounts admin, analyst, officer; passwords in {path}"


def seed(force: bool = False) -> str:
    settings = get_settings()
    directory = settings.seed_dir
    report = []
    with session_scope() as session:
        report.append(_initial_accounts(session, settings.data_dir))
        if session.scalar(select(func.count(Person.id))) and not force:
            report.append("person records exist: seed data not loaded (use --force to add what is missing)")
            return "\n".join(report)
        for name in FILES:
            path = directory / name
            if not path.exists():
                report.append(f"{name}: missing, skipped")
                continue
            created = persons.import_csv(session, _missing_only(session, path), SYSTEM)
            report.append(f"{name}: {created} records")
        for name in VIEW_FILES:
            path = directory / name
            if path.exists():
                report.append(f"{name}: {views.import_csv(session, path.read_bytes(), SYSTEM)} training views")
    # seed_data/ has no photos; record photos stored before face enrolment existed are enrolled here.
    from app.db import get_sessionmaker
    from app.faces.service import reencode

    counts = reencode(get_sessionmaker(), SYSTEM)
    if counts["encoded"] or counts["no_face"]:
        report.append(f"record photos enrolled for face search: {counts['encoded']} ({counts['no_face']} without a face)")
    return "\n".join(report)


SYNTHETIC_PERSONS = 300
SYNTHETIC_VIEWS = 5  # per person and condition, as the thesis's 5 training views per class
SYNTHETIC_SEED = 3_3_3_4  # section 3.3.3.4


def generate_synthetic(directory: Path, persons: int = SYNTHETIC_PERSONS, views: int = SYNTHETIC_VIEWS,
                       seed: int = SYNTHETIC_SEED) -> str:
    """Writes synthetic_persons.csv and synthetic_views.csv with the witness simulator (deterministic from
    seed; ``app.evaluation.witnesses``)."""
    import csv

    from app import vocabulary as vocab
    from app.evaluation.witnesses import simulate_population, simulate_views

    population = simulate_population(persons, seed)
    ids = [f"syn-{i + 1:04d}" for i in range(persons)]
    with open(directory / "synthetic_persons.csv", "w", newline="") as handle:
        writer = csv.writer(handle)
        writer.writerow(vocab.CSV_COLUMNS)
        for external_id, record in zip(ids, population.records(), strict=True):
            writer.writerow([external_id] + ["" if record.get(k) is None else record[k] for k in vocab.ATTRIBUTE_KEYS])
    with open(directory / "synthetic_views.csv", "w", newline="") as handle:
        writer = csv.writer(handle)
        writer.writerow(("person_external_id",) + vocab.ATTRIBUTE_KEYS + ("condition", "witness"))
        count = 0
        for offset, condition in enumerate(("viewed", "forensic")):
            simulated = simulate_views(population, views, condition, seed=seed + 1 + offset,
                                       witness_offset=offset * 10_000)
            for row, description, witness in zip(simulated.person, simulated.descriptions(), simulated.witness,
                                                 strict=True):
                writer.writerow([ids[int(row)]] + ["" if description.get(k) is None else description[k]
                                                   for k in vocab.ATTRIBUTE_KEYS] + [condition, f"sim-{int(witness)}"])
                count += 1
    return f"wrote {persons} synthetic records and {count} training views (seed {seed})"


def _missing_only(session, path: Path) -> bytes:  # noqa: ANN001
    """With --force, rows whose external_id already exists are left out (the rest still all-or-nothing)."""
    lines = path.read_bytes().splitlines(keepends=True)
    header, rows = lines[0], lines[1:]
    ids = [row.split(b",", 1)[0].decode() for row in rows]
    from app.persons.repository import existing_external_ids

    existing = existing_external_ids(session, ids)
    return header + b"".join(row for row, i in zip(rows, ids, strict=True) if i not in existing)
