"""fixtures: the parts that hold a body, and the scene each job plans among

Revision ID: 0003
Revises: 0002
Create Date: 2026-12-19
"""

from __future__ import annotations

import sqlalchemy as sa
from alembic import op

revision = "0003"
down_revision = "0002"
branch_labels = None
depends_on = None


def upgrade() -> None:
    op.create_table(
        "fixtures",
        sa.Column("id", sa.String(32), primary_key=True),
        sa.Column("tenant", sa.String(64), nullable=False, server_default="default"),
        sa.Column("body_id", sa.String(32), sa.ForeignKey("bodies.id", ondelete="CASCADE"),
                  nullable=False),
        sa.Column("name", sa.String(100), nullable=False),
        sa.Column("units", sa.String(8), nullable=False),
        sa.Column("transform", sa.JSON(), nullable=True),
        sa.Column("file_type", sa.String(16), nullable=False),
        sa.Column("sha256", sa.String(64), nullable=False),
        sa.Column("triangles", sa.Integer(), nullable=False),
        sa.Column("bounds", sa.JSON(), nullable=False),
        sa.Column("closed", sa.Boolean(), nullable=False),
        sa.Column("created_at", sa.DateTime(timezone=True), nullable=False),
        sa.UniqueConstraint("body_id", "name", name="uq_fixtures_body_name"),
    )
    op.create_index("ix_fixtures_tenant", "fixtures", ["tenant"])
    op.create_index("ix_fixtures_body_id", "fixtures", ["body_id"])
    op.create_index("ix_fixtures_sha256", "fixtures", ["sha256"])
    with op.batch_alter_table("jobs") as batch:
        batch.add_column(sa.Column("scene", sa.JSON(), nullable=True))


def downgrade() -> None:
    with op.batch_alter_table("jobs") as batch:
        batch.drop_column("scene")
    op.drop_index("ix_fixtures_sha256", "fixtures")
    op.drop_index("ix_fixtures_body_id", "fixtures")
    op.drop_index("ix_fixtures_tenant", "fixtures")
    op.drop_table("fixtures")
