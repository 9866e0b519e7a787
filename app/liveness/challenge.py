"""Drawing a challenge (section 6.2): which actions, in which order. Pure; the service stores and times it.

The rules come from the attack trials (docs/liveness.md): every challenge has a turn (the eye-and-mouth
cut-out answers blinks and mouth openings with a real face behind its holes; only a turn needs the whole
face's parallax), no action twice running (an assembled repeat has no closing between), and the
deliberate actions (mouth, turns) never read the same backwards, nor does the whole challenge: a
recording played in reverse then answers the wrong order (a turn or a mouth opening reversed is the same
action, so a palindromic challenge is answered by its own reversed recording)."""

from __future__ import annotations

import random
import secrets
from collections.abc import Sequence

from app.liveness.analysis import ACTIONS
from app.liveness.decision import DELIBERATE

TURNS = ("turn_left", "turn_right")


def acceptable(actions: Sequence[str]) -> bool:
    """True when `actions` keeps every rule above (and has at least three actions, all known)."""
    seq = tuple(actions)
    if len(seq) < 3 or any(a not in ACTIONS for a in seq):
        return False
    if not any(a in TURNS for a in seq):
        return False
    if any(x == y for x, y in zip(seq, seq[1:], strict=False)):
        return False
    deliberate = tuple(a for a in seq if a in DELIBERATE)
    return len(deliberate) >= 2 and deliberate != deliberate[::-1] and seq != seq[::-1]


def draw(rng: random.Random | None = None, lengths: Sequence[int] = (3, 4)) -> tuple[str, ...]:
    """A uniformly random acceptable challenge (rejection sampling; about a third of draws are kept).
    The default generator is the operating system's (``secrets``): the order cannot be predicted."""
    rng = rng or secrets.SystemRandom()
    while True:
        n = rng.choice(tuple(lengths))
        seq = tuple(rng.choice(ACTIONS) for _ in range(n))
        if acceptable(seq):
            return seq
