"""python -m app migrate | serve | worker | create-user | seed | evaluate | evaluate-faces | evaluate-liveness |
faces-reencode | audit-verify"""

from __future__ import annotations

import argparse
import json
import logging
import sys

from app.config import ROOT, configure_logging, get_settings


def _alembic_config():  # noqa: ANN202
    from alembic.config import Config

    config = Config()
    config.set_main_option("script_location", str(ROOT / "migrations"))
    config.set_main_option("sqlalchemy.url", get_settings().database_url.replace("%", "%%"))
    return config


def migrate(revision: str = "head") -> None:
    from alembic import command

    command.upgrade(_alembic_config(), revision)


def downgrade(revision: str) -> None:
    from alembic import command

    command.downgrade(_alembic_config(), revision)


def at_head() -> bool:
    from alembic.runtime.migration import MigrationContext
    from alembic.script import ScriptDirectory

    from app.db import get_engine

    script = ScriptDirectory.from_config(_alembic_config())
    with get_engine().connect() as connection:
        current = set(MigrationContext.configure(connection).get_current_heads())
    return current == set(script.get_heads())


def cmd_serve(args: argparse.Namespace) -> None:
    import uvicorn

    settings = get_settings()
    if not at_head():
        if settings.is_sqlite:
            logging.getLogger("app").warning("database is not at the latest migration: migrating now")
            migrate()
        else:
            sys.exit("The database is not at the latest migration: run `python -m app migrate` first.")
    # httptools and uvloop: uvicorn's C parser and event loop (h11 and asyncio cost a third of a
    # search's CPU here); uvloop also sets TCP_NODELAY on the sockets of `--workers` processes.
    uvicorn.run("app.main:create_app", factory=True, host=args.host or settings.host,
                port=args.port or settings.port, log_level="info",
                proxy_headers=bool(settings.forwarded_allow_ips),  # the login throttle's source
                forwarded_allow_ips=settings.forwarded_allow_ips or None,
                workers=args.workers or settings.serve_workers, http="httptools", loop="uvloop",
                access_log=settings.access_log)


def cmd_worker(args: argparse.Namespace) -> None:
    from app.worker import run_worker

    run_worker(args.threads)


def cmd_create_user(args: argparse.Namespace) -> None:
    from app.auth.service import create_user
    from app.db import session_scope
    from app.errors import AppError

    if not args.password_stdin:
        sys.exit("Pass --password-stdin and write the password on standard input.")
    password = sys.stdin.readline().rstrip("\r\n")
    try:
        with session_scope() as session:
            user = create_user(session, args.username, password, args.role, args.full_name)
            print(f"created {user.role} {user.username!r} (id {user.id})")
    except AppError as error:
        sys.exit(f"error: {error.message}")


def cmd_seed(args: argparse.Namespace) -> None:
    from app.seed import generate_synthetic, seed

    if args.regenerate:
        print(generate_synthetic(get_settings().seed_dir))
        return
    print(seed(force=args.force))


def cmd_evaluate(args: argparse.Namespace) -> None:
    from app.evaluation.evaluate import run_evaluation

    result = run_evaluation(persons=args.persons, train_views=args.train_views, test_views=args.test_views,
                            seed=args.seed, methods=args.methods or None, simulator=args.simulator,
                            answers=args.answers)
    if args.json:
        print(json.dumps(result.to_json(), indent=2))
    else:
        print(result.format_table())


def cmd_evaluate_faces(args: argparse.Namespace) -> None:
    import os

    # One BLAS thread: the matrices are small, and extra threads only spin on a busy 2-core machine.
    os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")
    from app.faces.evaluate import run_face_evaluation

    if args.fusion:
        from app.faces.fusion_eval import run_fusion_evaluation

        try:
            report = run_fusion_evaluation(args.dataset, description_method=args.fusion)
        except FileNotFoundError as error:
            sys.exit(f"error: {error}")
        print(json.dumps(report.to_json(), indent=2) if args.json else report.format_table())
        return
    try:
        report = run_face_evaluation(args.dataset, modern=args.modern, workers=args.workers)
    except FileNotFoundError as error:
        sys.exit(f"error: {error}")
    print(json.dumps(report.to_json(), indent=2) if args.json else report.format_table())


def cmd_faces_reencode(args: argparse.Namespace) -> None:
    from app.audit.service import Actor
    from app.db import get_sessionmaker
    from app.faces.service import reencode

    counts = reencode(get_sessionmaker(), Actor(None, "faces-reencode"), everything=args.all)
    print(", ".join(f"{k}: {v}" for k, v in counts.items()))


def cmd_evaluate_liveness(args: argparse.Namespace) -> None:
    from app.liveness.evaluation import run_all

    result = run_all(quick=args.quick, stereo=not args.no_stereo, issued_only=args.issued)
    print(json.dumps(result.to_json(), indent=2) if args.json else result.format_table())


def cmd_audit_verify(args: argparse.Namespace) -> None:
    from pathlib import Path

    from app.audit.anchor import check_trail
    from app.db import session_scope

    path = Path(args.anchors) if args.anchors else get_settings().audit_anchor_path
    with session_scope() as session:
        report = check_trail(session, path)
    if not report.ok:
        where = f" at row {report.first_bad_id}" if report.first_bad_id is not None else ""
        print(f"AUDIT CHAIN BROKEN{where}: {report.problem} ({report.checked} row(s) verified before it; "
              f"{report.anchors} anchor(s) in {path})")
        sys.exit(2)
    print(f"audit chain intact: {report.checked} row(s) checked")
    if report.anchors:
        print(f"{report.anchors} anchor(s) in {path} checked: every anchored row is there, with its hash "
              f"and the rows before it; {report.unanchored} row(s) after the newest anchor (row "
              f"{report.anchored_id}) not covered by one yet")
    elif report.checked:
        missing = "no anchor file at" if report.anchor_file is None else "no anchor in"
        print(f"WARNING: NOT ANCHORED: {missing} {path}: nothing outside the database shows that rows were "
              "not cut from the end or the chain rewritten (anchors are written by `serve`; was the file "
              "deleted?)", file=sys.stderr)
        if args.require_anchors:
            sys.exit(3)


def cmd_openapi(_: argparse.Namespace) -> None:
    from app.main import create_app

    print(json.dumps(create_app().openapi(), indent=1))


def main(argv: list[str] | None = None) -> None:
    configure_logging()
    parser = argparse.ArgumentParser(prog="python -m app", description=__doc__)
    sub = parser.add_subparsers(dest="command", required=True)

    p = sub.add_parser("migrate", help="apply every migration to DATABASE_URL")
    p.add_argument("revision", nargs="?", default="head")
    p.set_defaults(func=lambda a: migrate(a.revision))

    p = sub.add_parser("downgrade", help="revert migrations down to REVISION (e.g. base)")
    p.add_argument("revision")
    p.set_defaults(func=lambda a: downgrade(a.revision))

    p = sub.add_parser("serve", help="API + web console (+ the sketch worker in the embedded default)")
    p.add_argument("--host")
    p.add_argument("--port", type=int)
    p.add_argument("--workers", type=int, help="server processes (default 1; each keeps its own caches)")
    p.set_defaults(func=cmd_serve)

    p = sub.add_parser("worker", help="a sketch-job worker process")
    p.add_argument("--threads", type=int, default=1)
    p.set_defaults(func=cmd_worker)

    p = sub.add_parser("create-user", help="make an account (password read from stdin)")
    p.add_argument("username")
    p.add_argument("--role", required=True, choices=["admin", "analyst", "officer"])
    p.add_argument("--password-stdin", action="store_true")
    p.add_argument("--full-name", default="")
    p.set_defaults(func=cmd_create_user)

    p = sub.add_parser("seed", help="load seed_data/ into an empty database")
    p.add_argument("--force", action="store_true", help="load even if records exist (skips duplicates)")
    p.add_argument("--regenerate", action="store_true",
                   help="rewrite seed_data/synthetic_*.csv from the witness simulator (does not touch the database)")
    p.set_defaults(func=cmd_seed)

    p = sub.add_parser("evaluate", help="top-k accuracy of every ranking method on simulated witnesses")
    p.add_argument("--persons", type=int, default=300)
    p.add_argument("--train-views", type=int, default=5)
    p.add_argument("--test-views", type=int, default=2)
    p.add_argument("--seed", type=int, default=2024)
    p.add_argument("--methods", nargs="*")
    p.add_argument("--simulator", default="calibrated", choices=["calibrated", "calibrated_v1", "first_principles"],
                   help="witness simulator preset (see docs/evaluation.md)")
    p.add_argument("--answers", default="exact", choices=["exact", "bands"],
                   help="test witnesses say ages and heights as numbers, or as the band they fall in (ranges)")
    p.add_argument("--json", action="store_true")
    p.set_defaults(func=cmd_evaluate)

    p = sub.add_parser("evaluate-faces", help="the thesis's chapter 5 face experiments beside its figures")
    p.add_argument("--dataset", metavar="DIR", help="a face database laid out as sN/M.pgm (default: ORL)")
    p.add_argument("--modern", default="quick", choices=["off", "quick", "full"],
                   help="the modern method on partial faces: one held-out probe per person and condition "
                   "(quick), all six held-out images (full, ~6x longer) or none")
    p.add_argument("--workers", type=int, default=2, help="processes for the modern method's embeddings")
    p.add_argument("--fusion", nargs="?", const="witness_model", choices=["witness_model", "query"],
                   help="instead: a probe photo fused with a simulated witness's description, against "
                   "either alone (descriptions ranked by this method, default witness_model)")
    p.add_argument("--json", action="store_true")
    p.set_defaults(func=cmd_evaluate_faces)

    p = sub.add_parser("faces-reencode", help="re-encode record photos whose face encodings are missing or of "
                       "another model version (after a model change)")
    p.add_argument("--all", action="store_true", help="every photo, up to date or not")
    p.set_defaults(func=cmd_faces_reencode)

    p = sub.add_parser("evaluate-liveness", help="APCER per attack species and BPCER of each liveness method "
                       "(ISO/IEC 30107-3) on the real videos in ../shared/datasets; stereo on synthetic pairs")
    p.add_argument("--json", action="store_true")
    p.add_argument("--quick", action="store_true", help="plain captures only (no darker/smaller/mirrored variants)")
    p.add_argument("--no-stereo", action="store_true")
    p.add_argument("--issued", action="store_true", help="only the challenges the service issues (fast)")
    p.set_defaults(func=cmd_evaluate_liveness)

    p = sub.add_parser("openapi", help="print the OpenAPI schema (the console's client is generated from it)")
    p.set_defaults(func=cmd_openapi)

    p = sub.add_parser("audit-verify", help="check the audit trail's hash chain and its signed anchors")
    p.add_argument("--anchors", metavar="PATH", help="the anchor file to check against (default "
                   "EYEWITNESS_AUDIT_ANCHOR_PATH, <data_dir>/audit-anchors.log): e.g. a copy kept elsewhere")
    p.add_argument("--require-anchors", action="store_true",
                   help="exit 3 when the trail has rows but no anchor (default: a warning)")
    p.set_defaults(func=cmd_audit_verify)

    args = parser.parse_args(argv)
    args.func(args)
