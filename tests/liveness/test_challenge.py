"""The challenge rules: every draw has a turn, no action twice running, and neither the deliberate actions
nor the whole challenge read the same backwards (docs/liveness.md: the attack trials that need them)."""

from __future__ import annotations

import random
from collections import Counter

from app.liveness.challenge import acceptable, draw


def test_every_draw_keeps_the_rules_and_the_draws_vary() -> None:
    rng = random.Random(4)
    seen = [draw(rng) for _ in range(2000)]
    for seq in seen:
        assert 3 <= len(seq) <= 4
        assert {"turn_left", "turn_right"} & set(seq)
        assert all(x != y for x, y in zip(seq, seq[1:], strict=False))
        deliberate = [a for a in seq if a != "blink"]
        assert deliberate != deliberate[::-1]
    counts = Counter(seen)
    assert len(counts) > 30  # not a handful of fixed challenges
    assert Counter(a for seq in seen for a in seq).keys() == {"blink", "open_mouth", "turn_left", "turn_right"}


def test_the_default_draw_is_unpredictable_from_the_outside() -> None:
    assert len({draw() for _ in range(50)}) > 10


def test_the_rules_refuse_what_the_attacks_pass() -> None:
    assert not acceptable(("blink", "open_mouth", "blink"))  # no turn: the eye-and-mouth cut-out answers it
    assert not acceptable(("turn_left", "turn_right", "turn_left"))  # palindrome: its reversed recording answers it
    assert not acceptable(("blink", "turn_left", "open_mouth", "turn_left"))  # deliberate part reads back the same
    assert not acceptable(("turn_left", "turn_left", "open_mouth"))  # twice running
    assert not acceptable(("turn_left", "open_mouth"))  # fewer than three
    assert not acceptable(("turn_left", "nod", "open_mouth"))
    assert acceptable(("turn_left", "turn_right", "turn_left", "turn_right"))
    assert acceptable(("blink", "turn_left", "open_mouth"))
