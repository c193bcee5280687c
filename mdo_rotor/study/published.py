"""Published tables of a study, typed once in a YAML file beside it and read by the study and its
tests alike."""

from __future__ import annotations

from pathlib import Path

import yaml

from ..specs import DefinitionError


def read_published(path) -> dict:
    """The mapping in the YAML file ``path`` (``Path(__file__).with_name("published_tables.yaml")``
    from a study module); a :class:`~mdo_rotor.specs.DefinitionError` naming the file if it is
    missing or not a mapping."""
    path = Path(path)
    try:
        data = yaml.safe_load(path.read_text(encoding="utf-8"))
    except OSError as error:
        raise DefinitionError(str(path), "", f"cannot be read ({error.strerror or error})") from None
    except yaml.YAMLError as error:
        raise DefinitionError(str(path), "", f"is not valid YAML ({error})") from None
    if not isinstance(data, dict):
        raise DefinitionError(str(path), "", "must hold a mapping of tables")
    return data
