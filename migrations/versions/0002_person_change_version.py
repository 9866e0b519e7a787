"""person change version

Revision ID: 0002
Revises: 0001
Create Date: 2026-12-13

``persons.change_version``: the value of the persons change counter (``data_versions``) set by the
transaction that last created, changed, deleted or restored the record. The counter is bumped by one
row UPDATE per transaction, so writers take it one after another and a reader that sees counter K also
sees every record change numbered up to K: the search's in-memory gallery reloads only the records
with ``change_version`` above the one it has. Existing records get 0 (covered by any full load).
"""
from __future__ import annotations

from alembic import op
import sqlalchemy as sa

revision = '0002'
down_revision = '0001'
branch_labels = None
depends_on = None


def upgrade() -> None:
    with op.batch_alter_table('persons', schema=None) as batch_op:
        batch_op.add_column(sa.Column('change_version', sa.Integer(), server_default='0', nullable=False))
        batch_op.create_index(batch_op.f('ix_persons_change_version'), ['change_version'], unique=False)


def downgrade() -> None:
    with op.batch_alter_table('persons', schema=None) as batch_op:
        batch_op.drop_index(batch_op.f('ix_persons_change_version'))
        batch_op.drop_column('change_version')
