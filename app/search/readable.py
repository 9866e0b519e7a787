"""What makes a search answer readable (issue 19 item 5): each result's grid of the answers as said
beside the record's values, a score relative to the top one, ties marked as ties, and how many results
carry real weight. The same for a live search and a stored one reopened (docs/search.md, "Reading the
results")."""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from typing import Any

from app import vocabulary as vocab
from app.search.methods.query import AGE_WINDOW, HEIGHT_WINDOW, WIDEN_RANGES

# A result carries real weight when its score is at least this share of the top result's.
WEIGHT_SHARE = 0.1
WEIGHT_RULE = (f"a result carries real weight when its score is at least {WEIGHT_SHARE:g} of the top "
               "result's score (relative_score >= 0.1)")
# Scores this close are one tie (they are sums of a few fractions; float noise is not a difference).
_TIE = 1e-9


def verdict(key: str, said: object, record: object) -> str:
    """agrees | disagrees | not_compared for one answer as said against one record value. Age and
    height agree within the query method's window: an exact answer +-5 years / cm, a range as said
    (``query.WIDEN_RANGES``)."""
    if said is None or record is None:
        return "not_compared"
    if key in vocab.RANGE_KEYS:
        low, high = vocab.bounds(said)  # type: ignore[misc]
        if not isinstance(said, dict) or WIDEN_RANGES:
            width = AGE_WINDOW if key == "age" else HEIGHT_WINDOW
            low, high = low - width, high + width
        return "agrees" if low - 1e-3 <= float(record) <= high + 1e-3 else "disagrees"  # type: ignore[arg-type]
    return "agrees" if said == record else "disagrees"


def grid(descriptions: Sequence[Mapping[str, Any]], record: Mapping[str, Any],
         trusted: Sequence[str] | None) -> list[dict[str, Any]]:
    """Per attribute (vocabulary order): every witness's answer as said, the record's value, and whether
    they agree (an attribute outside ``trusted`` is not compared)."""
    out = []
    for attribute in vocab.ATTRIBUTES:
        key = attribute.key
        said = [d.get(key) for d in descriptions]
        value = record.get(key)
        used = trusted is None or key in trusted
        verdicts = [verdict(key, s, value) if used else "not_compared" for s in said]
        compared = [v for v in verdicts if v != "not_compared"]
        overall = ("not_compared" if not compared else "disagrees" if "disagrees" in compared else "agrees")
        texts = [vocab.said_text(key, s) for s in said]
        out.append({"key": key, "label": attribute.label, "said": said,
                    "said_text": "; ".join(texts) if len(texts) > 1 else texts[0],
                    "record": value, "record_text": vocab.said_text(key, value),
                    "verdict": overall, "verdicts": verdicts})
    return out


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
