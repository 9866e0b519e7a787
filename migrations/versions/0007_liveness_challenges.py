"""liveness challenges

Revision ID: 0007
Revises: 0006
Create Date: 2026-12-22

Issue 22: the challenges of section 6.2's challenge and response (app/liveness): the server's random
actions, who was issued them, when they expire, and the verdict once answered (answered once: the
response route claims a row with a conditional UPDATE on ``answered_at IS NULL``). No video is kept.
"""
from __future__ import annotations

import sqlalchemy as sa
from alembic import op
from sqlalchemy.dialects import postgresql

revision = '0007'
down_revision = '0006'
branch_labels = None
depends_on = None

# Frozen here (not imported from app/) so the migration means the same thing forever.
JSON = sa.JSON().with_variant(postgresql.JSONB(), 'postgresql')


def upgrade() -> None:
    op.create_table('liveness_challenges',
    sa.Column('id', sa.Integer(), nullable=False),
    sa.Column('public_id', sa.String(length=32), nullable=False),
    sa.Column('actions', JSON, nullable=False),
    sa.Column('person_id', sa.Integer(), nullable=True),
    sa.Column('issued_by_id', sa.Integer(), nullable=False),
    sa.Column('issued_by', sa.String(length=64), nullable=False),
    sa.Column('issued_at', sa.DateTime(timezone=True), nullable=False),
    sa.Column('expires_at', sa.DateTime(timezone=True), nullable=False),
    sa.Column('answered_at', sa.DateTime(timezone=True), nullable=True),
    sa.Column('live', sa.Boolean(), nullable=True),
    sa.Column('verdict', JSON, nullable=True),
    sa.Column('previewed_at', sa.DateTime(timezone=True), nullable=True),
    sa.ForeignKeyConstraint(['issued_by_id'], ['users.id'], name=op.f('fk_liveness_challenges_issued_by_id_users')),
    sa.ForeignKeyConstraint(['person_id'], ['persons.id'], name=op.f('fk_liveness_challenges_person_id_persons')),
    sa.PrimaryKeyConstraint('id', name=op.f('pk_liveness_challenges')),
    sa.UniqueConstraint('public_id', name=op.f('uq_liveness_challenges_public_id'))
    )
    with op.batch_alter_table('liveness_challenges', schema=None) as batch_op:
        batch_op.create_index(batch_op.f('ix_liveness_challenges_issued_by_id'), ['issued_by_id'], unique=False)


def downgrade() -> None:
    with op.batch_alter_table('liveness_challenges', schema=None) as batch_op:
        batch_op.drop_index(batch_op.f('ix_liveness_challenges_issued_by_id'))
    op.drop_table('liveness_challenges')
