"""The migrations build exactly the schema the models declare, and step down and up again."""

from __future__ import annotations

from alembic import command
from alembic.autogenerate import compare_metadata
from alembic.config import Config
from alembic.migration import MigrationContext

from app.db import MIGRATIONS, make_engine, upgrade
from app.models import Base
from app.settings import Settings


def _differences(url: str) -> list[object]:
    engine = make_engine(url)
    with engine.connect() as c:
        found = list(compare_metadata(MigrationContext.configure(c), Base.metadata))
    engine.dispose()
    return found


def test_the_migrated_schema_is_the_models_and_the_last_step_reverses(settings: Settings
                                                                     ) -> None:
    """After `upgrade head` autogenerate finds nothing to add or drop (the fixtures table and
    the jobs' scene included); downgrading the last step and upgrading again gives the same."""
    settings.data_dir.mkdir(parents=True, exist_ok=True)  # where the SQLite file goes
    url = settings.sqlalchemy_url
    upgrade(url)
    assert _differences(url) == []
    cfg = Config()
    cfg.set_main_option("script_location", str(MIGRATIONS))
    cfg.set_main_option("sqlalchemy.url", url.replace("%", "%%"))
    command.downgrade(cfg, "0002")
    assert _differences(url) != []  # the fixtures table is gone: the check can fail
    upgrade(url)
    assert _differences(url) == []
