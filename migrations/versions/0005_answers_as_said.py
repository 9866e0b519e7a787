"""answers as said

Revision ID: 0005
Revises: 0004
Create Date: 2026-12-22

Issue 19 item 1: an age or a height is kept as the witness said it, an exact value or a range.

* ``training_views`` gains ``age_to`` and ``height_cm_to``: when set, the answer is the range from
  ``age`` (``height_cm``) to it; when null, the answer is the exact value (or unknown).
* Stored statements (their ``answers`` JSON) keep their meaning. Before this revision the console stored
  a pick of a Table 3.3.2 band as the band's middle rounded half up (ages 12, 18, 23, 28, ... 98; heights
  129, 142, 151, 160, 169, 178, 187, 197, 216 cm) and had no other way to give an age or a height, so a
  stored value equal to one of those middles is read as that band's pick and becomes the band's range
  (``app.vocabulary.band_range``: 31-35 years, 174-183 cm for 5.7-6.0 ft). Every other value stays
  exact. A statement sent through the API with an exact 33 years is widened to 31-35 years by this rule:
  that shows less precision than was given, never more (the harm issue 19 names is the other way round).
  Statements are append-only (migration 0001's triggers): the trigger is lifted for this one update and
  put back. Drafts (opaque to the server) and past search requests are left as they were.

Downgrade: a range goes back to the middle the console stored (a band's pick) or its middle rounded.
"""
from __future__ import annotations

import json
import math

import sqlalchemy as sa
from alembic import op

revision = '0005'
down_revision = '0004'
branch_labels = None
depends_on = None

FOOT_CM = 30.48
# Table 3.3.2 as app.vocabulary had it at this revision (copied: a migration must not change with the app).
_AGE_BANDS = [(10, 14), (15, 20)] + [(low, min(low + 4, 100)) for low in range(21, 101, 5)]
_FEET = [4.5, 4.8, 5.1, 5.4, 5.7, 6.0, 6.3, 6.6]
_HEIGHT_BANDS = ([(120, round(_FEET[0] * FOOT_CM, 2))]
                 + [(round(a * FOOT_CM, 2), round(b * FOOT_CM, 2)) for a, b in zip(_FEET, _FEET[1:])]
                 + [(round(_FEET[-1] * FOOT_CM, 2), 230)])


def _half_up(x: float) -> int:
    return int(math.floor(x + 0.5))


def _ranges(key: str) -> dict[int, dict[str, int]]:
    """Console middle -> the band's range as now stored."""
    if key == 'age':
        return {_half_up((lo + hi) / 2): {'from': int(lo), 'to': int(hi)} for lo, hi in _AGE_BANDS}
    return {_half_up((lo + hi) / 2): {'from': _half_up(lo), 'to': _half_up(hi)} for lo, hi in _HEIGHT_BANDS}


def _as_said(answers: dict) -> dict:
    out = dict(answers)
    for key in ('age', 'height_cm'):
        value = out.get(key)
        if isinstance(value, (int, float)) and not isinstance(value, bool) and float(value).is_integer():
            band = _ranges(key).get(int(value))
            if band is not None:
                out[key] = band
    return out


def _as_before(answers: dict) -> dict:
    out = dict(answers)
    for key in ('age', 'height_cm'):
        value = out.get(key)
        if isinstance(value, dict):
            middles = {(r['from'], r['to']): m for m, r in _ranges(key).items()}
            middle = middles.get((value['from'], value['to']), _half_up((value['from'] + value['to']) / 2))
            out[key] = int(middle) if key == 'age' else float(middle)
    return out


def _rewrite_statements(convert) -> None:  # noqa: ANN001
    bind = op.get_bind()
    postgres = bind.dialect.name == 'postgresql'
    if postgres:
        op.execute('ALTER TABLE statements DISABLE TRIGGER statements_append_only')
    else:
        op.execute('DROP TRIGGER IF EXISTS statements_no_update')
    rows = bind.execute(sa.text('SELECT id, answers FROM statements')).all()
    for statement_id, answers in rows:
        data = json.loads(answers) if isinstance(answers, str) else answers
        new = convert(data or {})
        if new != data:
            value = 'CAST(:answers AS jsonb)' if postgres else ':answers'
            bind.execute(sa.text(f'UPDATE statements SET answers = {value} WHERE id = :id'),
                         {'answers': json.dumps(new), 'id': statement_id})
    if postgres:
        op.execute('ALTER TABLE statements ENABLE TRIGGER statements_append_only')
    else:
        op.execute("CREATE TRIGGER statements_no_update BEFORE UPDATE ON statements "
                   "BEGIN SELECT RAISE(ABORT, 'statements is append-only: UPDATE refused'); END")


def upgrade() -> None:
    with op.batch_alter_table('training_views', schema=None) as batch_op:
        batch_op.add_column(sa.Column('age_to', sa.SmallInteger(), nullable=True))
        batch_op.add_column(sa.Column('height_cm_to', sa.Float(), nullable=True))
    _rewrite_statements(_as_said)


def downgrade() -> None:
    _rewrite_statements(_as_before)
    bind = op.get_bind()
    # A range view goes back to its middle.
    bind.execute(sa.text('UPDATE training_views SET age = (age + age_to) / 2 WHERE age_to IS NOT NULL'))
    bind.execute(sa.text('UPDATE training_views SET height_cm = (height_cm + height_cm_to) / 2 '
                         'WHERE height_cm_to IS NOT NULL'))
    with op.batch_alter_table('training_views', schema=None) as batch_op:
        batch_op.drop_column('height_cm_to')
        batch_op.drop_column('age_to')
