"""What makes a search answer readable (issue 19 item 5): each result's grid of the answers as said
beside the record's values, a score relative to the top one, ties marked as ties, and how many results
carry real weight. The same for a live search and a stored one reopened (docs/search.md, "Reading the
results")."""

from __future__ import annotations

from collections.abc import Callable, Mapping, Sequence
from typing import Any

from app import vocabulary as vocab
from app.search.methods.query import AGE_WINDOW, HEIGHT_WINDOW, WIDEN_RANGES

# A result carries real weight when its score is at least this share of the top result's.
WEIGHT_SHARE = 0.1
WEIGHT_RULE = (f"a result carries real weight when its score is at least {WEIGHT_SHARE:g} of the top "
               "result's score (relative_score >= 0.1)")
# A record value's text, by (attribute, value): records repeat the same few codes.
_RECORD_TEXT: dict[tuple[str, Any], str] = {}
# Scores this close are one tie (they are sums of a few fractions; float noise is not a difference).
_TIE = 1e-9


def _window(key: str, said: object) -> tuple[float, float]:
    """The values of ``key`` that agree with an age or height as said: an exact answer +-5 years / cm,
    a range as said widened by the same (``query.WIDEN_RANGES``), as the query method filters."""
    low, high = vocab.bounds(said)  # type: ignore[misc]
    if not isinstance(said, dict) or WIDEN_RANGES:
        width = AGE_WINDOW if key == "age" else HEIGHT_WINDOW
        low, high = low - width, high + width
    return low - 1e-3, high + 1e-3


def verdict(key: str, said: object, record: object) -> str:
    """agrees | disagrees | not_compared for one answer as said against one record value."""
    if said is None or record is None:
        return "not_compared"
    if key in vocab.RANGE_KEYS:
        low, high = _window(key, said)
        return "agrees" if low <= float(record) <= high else "disagrees"  # type: ignore[arg-type]
    return "agrees" if said == record else "disagrees"


def grid_of(descriptions: Sequence[Mapping[str, Any]],
            trusted: Sequence[str] | None) -> Callable[[Mapping[str, Any]], list[dict[str, Any]]]:
    """The grid of every result of one search: what was said is quoted once, then each record compared
    (a search builds 30 of these: docs/findings.md B13)."""
    said_rows = []
    for attribute in vocab.ATTRIBUTES:
        key = attribute.key
        said = [d.get(key) for d in descriptions]
        texts = [vocab.said_text(key, s) for s in said]
        used = trusted is None or key in trusted
        windows = [_window(key, s) if s is not None and key in vocab.RANGE_KEYS else None for s in said]
        said_rows.append((attribute, said, "; ".join(texts) if len(texts) > 1 else texts[0], used, windows))

    def grid(record: Mapping[str, Any]) -> list[dict[str, Any]]:
        out = []
        for attribute, said, said_text, used, windows in said_rows:
            key = attribute.key
            value = record.get(key)
            if not used or value is None:
                verdicts = ["not_compared"] * len(said)
            elif key in vocab.RANGE_KEYS:
                verdicts = ["not_compared" if w is None else "agrees" if w[0] <= float(value) <= w[1]
                            else "disagrees" for w in windows]
            else:
                verdicts = ["not_compared" if s is None else "agrees" if s == value else "disagrees"
                            for s in said]
            overall = ("disagrees" if "disagrees" in verdicts else "agrees" if "agrees" in verdicts
                       else "not_compared")
            text = _RECORD_TEXT.get((key, value))
            if text is None:
                text = _RECORD_TEXT[(key, value)] = vocab.said_text(key, value)
                if len(_RECORD_TEXT) > 100_000:  # (heights are many: bounded)
                    _RECORD_TEXT.clear()
            out.append({"key": key, "label": attribute.label, "said": said, "said_text": said_text,
                        "record": value, "record_text": text,
                        "verdict": overall, "verdicts": verdicts})
        return out

    return grid


def grid(descriptions: Sequence[Mapping[str, Any]], record: Mapping[str, Any],
         trusted: Sequence[str] | None) -> list[dict[str, Any]]:
    """Per attribute (vocabulary order): every witness's answer as said, the record's value, and whether
    they agree (an attribute outside ``trusted`` is not compared)."""
    return grid_of(descriptions, trusted)(record)


def annotate(results: list[dict[str, Any]]) -> dict[str, Any]:
    """Adds ``relative_score``, ``tie_group`` and ``tied`` to each result (best first) and returns the
    answer's ``top_ties``, ``carrying_weight`` and ``weight_rule``."""
    top = results[0]["score"] if results else 0.0
    group, previous, sizes = 0, None, {}
    for result in results:
        score = float(result["score"])
        if previous is None or abs(score - previous) > _TIE:
            group += 1
            previous = score
        result["relative_score"] = round(score / top, 6) if top > 0 else 0.0
        result["tie_group"] = group
        sizes[group] = sizes.get(group, 0) + 1
    for result in results:
        result["tied"] = sizes[result["tie_group"]] > 1
    return {"top_ties": sizes.get(1, 0),
            "carrying_weight": sum(1 for r in results if top > 0 and r["relative_score"] >= WEIGHT_SHARE),
            "weight_rule": WEIGHT_RULE}
