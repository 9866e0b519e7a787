"""face encodings

Revision ID: 0006
Revises: 0005
Create Date: 2026-12-22

Issue 21: face recognition of record photos. ``photo_faces`` keeps, per record photo, every face the
detector found and the one enrolled for search (or the warning when there is none); ``face_encodings``
the features each face method needs, with the model's name and version (``python -m app
faces-reencode`` rewrites them after a model change).
"""
from __future__ import annotations

import sqlalchemy as sa
from alembic import op
from sqlalchemy.dialects import postgresql

revision = '0006'
down_revision = '0005'
branch_labels = None
depends_on = None

JSON = sa.JSON().with_variant(postgresql.JSONB(astext_type=sa.Text()), 'postgresql')


def upgrade() -> None:
    op.create_table('photo_faces',
    sa.Column('photo_id', sa.Integer(), nullable=False),
    sa.Column('person_id', sa.Integer(), nullable=False),
    sa.Column('faces', JSON, nullable=False),
    sa.Column('chosen', sa.Integer(), nullable=True),
    sa.Column('eyes', JSON, nullable=True),
    sa.Column('found_by', sa.String(length=16), nullable=False),
    sa.Column('warning', sa.Text(), nullable=True),
    sa.Column('enrolled_at', sa.DateTime(timezone=True), nullable=False),
    sa.Column('enrolled_by', sa.String(length=64), nullable=False),
    sa.ForeignKeyConstraint(['person_id'], ['persons.id'], name=op.f('fk_photo_faces_person_id_persons')),
    sa.ForeignKeyConstraint(['photo_id'], ['person_photos.id'], name=op.f('fk_photo_faces_photo_id_person_photos')),
    sa.PrimaryKeyConstraint('photo_id', name=op.f('pk_photo_faces'))
    )
    with op.batch_alter_table('photo_faces', schema=None) as batch_op:
        batch_op.create_index(batch_op.f('ix_photo_faces_person_id'), ['person_id'], unique=False)

    op.create_table('face_encodings',
    sa.Column('id', sa.Integer(), nullable=False),
    sa.Column('photo_id', sa.Integer(), nullable=False),
    sa.Column('person_id', sa.Integer(), nullable=False),
    sa.Column('feature', sa.String(length=32), nullable=False),
    sa.Column('model_name', sa.String(length=128), nullable=False),
    sa.Column('model_version', sa.String(length=64), nullable=False),
    sa.Column('parts', JSON, nullable=False),
    sa.Column('dim', sa.Integer(), nullable=False),
    sa.Column('dtype', sa.String(length=8), nullable=False),
    sa.Column('data', sa.LargeBinary(), nullable=False),
    sa.Column('created_at', sa.DateTime(timezone=True), nullable=False),
    sa.ForeignKeyConstraint(['person_id'], ['persons.id'], name=op.f('fk_face_encodings_person_id_persons')),
    sa.ForeignKeyConstraint(['photo_id'], ['person_photos.id'], name=op.f('fk_face_encodings_photo_id_person_photos')),
    sa.PrimaryKeyConstraint('id', name=op.f('pk_face_encodings')),
    sa.UniqueConstraint('photo_id', 'feature', name=op.f('uq_face_encodings_photo_id'))
    )
    with op.batch_alter_table('face_encodings', schema=None) as batch_op:
        batch_op.create_index(batch_op.f('ix_face_encodings_person_id'), ['person_id'], unique=False)
        batch_op.create_index(batch_op.f('ix_face_encodings_photo_id'), ['photo_id'], unique=False)


def downgrade() -> None:
    with op.batch_alter_table('face_encodings', schema=None) as batch_op:
        batch_op.drop_index(batch_op.f('ix_face_encodings_photo_id'))
        batch_op.drop_index(batch_op.f('ix_face_encodings_person_id'))
    op.drop_table('face_encodings')
    with op.batch_alter_table('photo_faces', schema=None) as batch_op:
        batch_op.drop_index(batch_op.f('ix_photo_faces_person_id'))
    op.drop_table('photo_faces')
