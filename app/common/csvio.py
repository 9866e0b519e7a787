"""CSV in and out: strict parsing with every problem listed, and export safe from formula injection."""

from __future__ import annotations

import csv
import io
from collections.abc import Iterable, Sequence
from typing import Any

from app.common.text import forbidden_character
from app.errors import AppError, InvalidInput, PayloadTooLarge

FORMULA_PREFIXES = ("=", "+", "-", "@", "\t", "\r")


class CsvRejected(InvalidInput):
    """The whole file is refused; `errors` lists every bad row/column (nothing was stored)."""

    error = "invalid_csv"

    def __init__(self, message: str, errors: list[dict[str, Any]]):
        super().__init__(message, errors)
        self.errors = errors

    def body(self) -> dict[str, Any]:
        return {"error": self.error, "message": self.message, "created": 0, "errors": self.errors}


def parse_csv(
    body: bytes,
    *,
    required: Sequence[str],
    optional: Sequence[str] = (),
    max_bytes: int,
    max_rows: int,
    problems: list[dict[str, Any]] | None = None,
) -> list[tuple[int, dict[str, str] | None]]:
    """Bytes -> [(line number, {column: cell})]. Raises CsvRejected/PayloadTooLarge with an actionable message.

    ``problems``: a list the caller checks the cells with; the rows' own problems (too few or too many
    cells, control characters, broken quoting) are added to it instead of refusing the file here, so one
    short row does not hide the other rows' errors (the caller refuses the file with all of them). A row
    with the wrong number of cells is then (line, None)."""
    collect = problems is not None
    problems = problems if problems is not None else []
    if len(body) > max_bytes:
        raise PayloadTooLarge(f"CSV file is {len(body):,} bytes; the limit is {max_bytes:,} bytes. Split it.")
    if not body.strip():
        raise CsvRejected("The CSV file is empty; the first line must be the header: " + ",".join(required),
                          [{"row": 0, "line": 1, "column": None, "value": "", "message": "empty file"}])
    try:
        text = body.decode("utf-8-sig")
    except UnicodeDecodeError as error:
        raise CsvRejected(
            f"The CSV file is not UTF-8 (byte {error.start} is invalid). Save it as 'CSV UTF-8' and retry.",
            [{"row": 0, "line": None, "column": None, "value": "", "message": "not UTF-8"}],
        ) from None
    reader = csv.reader(io.StringIO(text, newline=""), strict=True)
    try:
        header = [h.strip() for h in next(reader)]
    except csv.Error as error:
        raise CsvRejected(f"The header line is not valid CSV: {error}",
                          [{"row": 0, "line": 1, "column": None, "value": "", "message": str(error)}]) from None
    allowed = list(required) + list(optional)
    header_problems: list[dict[str, Any]] = []
    missing = [c for c in required if c not in header]
    unknown = [c for c in header if c not in allowed]
    duplicated = sorted({c for c in header if header.count(c) > 1})
    for column in missing:
        header_problems.append({"row": 0, "line": 1, "column": column, "value": None,
                         "message": f"required column {column!r} is missing"})
    for column in unknown:
        header_problems.append({"row": 0, "line": 1, "column": column, "value": column,
                         "message": f"unknown column {column!r}; allowed columns: {', '.join(allowed)}"})
    for column in duplicated:
        header_problems.append({"row": 0, "line": 1, "column": column, "value": column,
                         "message": f"column {column!r} appears more than once"})
    if header_problems:
        raise CsvRejected("The header does not match; expected columns: " + ",".join(allowed), header_problems)
    rows: list[tuple[int, dict[str, str] | None]] = []
    try:
        for record in reader:
            line = reader.line_num
            if not record or all(not cell.strip() for cell in record):
                continue
            if len(rows) >= max_rows:
                raise PayloadTooLarge(f"The CSV file has more than {max_rows:,} rows; split it.")
            if len(record) != len(header):
                problems.append({"row": len(rows) + 1, "line": line, "column": None, "value": None,
                                 "message": f"has {len(record)} cells, the header has {len(header)}"})
                rows.append((line, None))
                continue
            cells = {h: cell.strip() for h, cell in zip(header, record, strict=True)}
            for column, cell in cells.items():
                bad = forbidden_character(cell)
                if bad is not None:
                    problems.append({"row": len(rows) + 1, "line": line, "column": column, "value": None,
                                     "message": f"contains the control character {bad}"})
            rows.append((line, cells))
    except csv.Error as error:
        problems.append({"row": len(rows) + 1, "line": reader.line_num, "column": None, "value": None,
                         "message": f"not valid CSV: {error}"})
    if problems and not collect:
        raise CsvRejected(f"{len(problems)} row(s) of the CSV file are malformed; nothing was imported.",
                          problems)
    if not rows:
        raise CsvRejected("The CSV file has a header but no rows.",
                          [{"row": 0, "line": 2, "column": None, "value": "", "message": "no data rows"}])
    return rows


def safe_cell(value: Any) -> str:
    """A cell a spreadsheet will not execute: text starting like a formula gets a leading apostrophe."""
    if value is None:
        return ""
    text = str(value)
    if text.startswith(FORMULA_PREFIXES):
        return "'" + text
    return text


def write_csv(columns: Sequence[str], rows: Iterable[Sequence[Any]]) -> Iterable[str]:
    buffer = io.StringIO()
    writer = csv.writer(buffer, lineterminator="\r\n")
    writer.writerow(columns)
    yield buffer.getvalue()
    for row in rows:
        buffer.seek(0)
        buffer.truncate()
        writer.writerow([safe_cell(v) for v in row])
        yield buffer.getvalue()


__all__ = ["AppError", "CsvRejected", "parse_csv", "safe_cell", "write_csv"]
