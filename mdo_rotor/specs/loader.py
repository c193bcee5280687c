"""Loading definitions from YAML files, built-in names and inline mappings.

Every definition file has ``kind`` and ``name``; optional ``description``, ``sources`` (citations)
and ``assumptions`` (``{dotted.field: reason}`` for every value not taken from a source; each key
must name a field present in the file, so the list cannot drift from the data).

Wherever a definition refers to another (a rotor's airfoil, a section's material, a vehicle's
rotor), the reference may be a built-in name, a path to a file (relative to the referring file),
or an inline mapping of the same fields.
"""

from __future__ import annotations

import re
import stat
from dataclasses import dataclass, field
from pathlib import Path

import yaml

from .. import data as builtin_data
from .airfoil import parse_airfoil
from .errors import DefinitionError
from .flight_condition import parse_flight_condition
from .material import parse_material
from .reader import Fields, LoadContext
from .rotor import parse_rotor
from .section import parse_section
from .vehicle import parse_vehicle

PARSERS = {
    "rotor": parse_rotor,
    "vehicle": parse_vehicle,
    "section": parse_section,
    "material": parse_material,
    "airfoil": parse_airfoil,
    "flight_condition": parse_flight_condition,
}
KINDS = tuple(PARSERS)
NAME_PATTERN = re.compile(r"^[A-Za-z][A-Za-z0-9_.-]*$")
_BUILTIN_CACHE: dict[tuple[str, str], object] = {}
MAX_FILE_BYTES = 16 * 1024 * 1024   # far beyond any definition (the largest table is ~100 kB)
MAX_DEPTH = 24                      # nesting of mappings and lists
MAX_NODES = 500_000                 # values in a document, aliases counted each time they are used


class DuplicateKey(yaml.YAMLError):
    """A mapping repeats a key (YAML forbids it; PyYAML would keep the last silently)."""

    def __init__(self, key, first: str, second: str):
        super().__init__(f"the key '{key}' appears twice in one mapping, at {first} and again at {second}")


class _YamlLoader(yaml.SafeLoader):
    """Safe YAML loader that reads ``1e6`` and ``2.5E-3`` as numbers (YAML 1.2), where
    PyYAML's YAML 1.1 rules would make them strings, and rejects repeated keys."""

    def construct_mapping(self, node, deep=False):
        seen = {}
        for key_node, _ in node.value:
            if key_node.tag == "tag:yaml.org,2002:merge":
                continue            # merged keys may be overridden by explicit ones, as YAML says
            key = self.construct_object(key_node, deep=True)
            mark = key_node.start_mark
            where = f"line {mark.line + 1}, column {mark.column + 1}"
            try:
                if key in seen:
                    raise DuplicateKey(key, seen[key], where)
                seen[key] = where
            except TypeError:       # an unhashable key: PyYAML reports it below
                continue
        return super().construct_mapping(node, deep)


_YamlLoader.yaml_implicit_resolvers = {
    key: [(tag, regexp) for tag, regexp in resolvers if tag != "tag:yaml.org,2002:float"]
    for key, resolvers in yaml.SafeLoader.yaml_implicit_resolvers.items()
}
_YamlLoader.add_implicit_resolver(
    "tag:yaml.org,2002:float",
    re.compile(r"""^(?:[-+]?(?:\d[\d_]*\.[\d_]*|\.\d[\d_]*)(?:[eE][-+]?\d+)?
                  |[-+]?\d[\d_]*[eE][-+]?\d+
                  |[-+]?\.(?:inf|Inf|INF)
                  |\.(?:nan|NaN|NAN))$""", re.X),
    list("-+0123456789."),
)


@dataclass(frozen=True)
class DefinitionInfo:
    """What a file says about itself besides its data: citations and marked assumptions."""

    kind: str
    name: str
    description: str = ""
    sources: tuple[str, ...] = ()
    assumptions: dict = field(default_factory=dict)


def load(reference: str | Path, kind: str | None = None):
    """Load a definition from a YAML file path or a built-in name.

    Parameters
    ----------
    reference : str or Path
        A file path (anything ending in ``.yaml``/``.yml`` or naming an existing file), or the name
        of a built-in definition.
    kind : str, optional
        Expected kind (``rotor``, ``vehicle``, ``section``, ``material``, ``airfoil``,
        ``flight_condition``); any kind when None.

    Returns
    -------
    spec
        The typed, validated definition (``RotorSpec``, ``VehicleSpec``, ...).

    Raises
    ------
    DefinitionError
        Naming the file, the field and the reason.
    """
    return _Loader().load_reference(str(reference), kind)


def load_with_info(reference: str | Path, kind: str | None = None):
    """Like :func:`load`, also returning the file's :class:`DefinitionInfo`."""
    loader = _Loader()
    spec = loader.load_reference(str(reference), kind)
    return spec, loader.top_info


def find_builtin(name: str, kind: str | None = None) -> list[str]:
    """Kinds that have a built-in called ``name``."""
    kinds = (kind,) if kind else KINDS
    return [k for k in kinds if name in builtin_data.names(k)]


class _Loader:
    """One load: resolves references, detects reference cycles, caches built-ins."""

    def __init__(self):
        self._stack: list[str] = []
        self.top_info: DefinitionInfo | None = None

    # ------------------------------------------------------------------------- entry points
    def load_reference(self, reference: str, kind: str | None):
        if not reference.strip():
            raise DefinitionError(repr(reference), "", "empty: give a file path or the name of a built-in definition")
        if _looks_like_path(reference) or _exists(Path(reference)):
            return self.load_file(Path(reference), reference, kind)
        kinds = find_builtin(reference, kind)
        if not kinds:
            what = f"built-in {kind}" if kind else "file or built-in definition"
            raise DefinitionError(reference, "", f"no {what} of that name; `mdo-rotor list` shows "
                                  "the built-ins" + _suggest(reference, kind))
        if len(kinds) > 1:
            raise DefinitionError(reference, "", f"ambiguous: built-in {' and '.join(kinds)} share this name")
        return self.load_builtin(kinds[0], reference)

    def load_builtin(self, kind: str, name: str):
        key = (kind, name)
        if key in _BUILTIN_CACHE and self.top_info is not None:
            return _BUILTIN_CACHE[key]
        text = builtin_data.read_text(kind, name)
        source = f"built-in {kind} '{name}'"
        spec = self._parse_text(text, source, None, kind)
        _BUILTIN_CACHE[key] = spec
        return spec

    def load_file(self, path: Path, shown: str, kind: str | None):
        problem = file_problem(path)
        if problem:
            raise DefinitionError(shown, "", problem)
        try:
            with open(path, "rb") as stream:
                data = stream.read(MAX_FILE_BYTES + 1)
        except OSError as error:
            raise DefinitionError(shown, "", f"cannot be read ({error.strerror or error})") from None
        if len(data) > MAX_FILE_BYTES:
            raise DefinitionError(shown, "", f"is larger than {MAX_FILE_BYTES // 2**20} MiB; not a definition file")
        try:
            text = data.decode("utf-8")
        except UnicodeDecodeError as error:
            line = data[: error.start].count(b"\n") + 1
            reason = f"is not UTF-8 text (byte {data[error.start]:#04x} at line {line})"
            raise DefinitionError(shown, "", reason) from None
        return self._parse_text(text, shown, path.resolve().parent, kind, identity=str(path.resolve()))

    # ------------------------------------------------------------------------- parsing
    def _parse_text(self, text: str, source: str, directory: Path | None, kind: str | None,
                    identity: str | None = None):
        identity = identity or source
        if identity in self._stack:
            chain = " -> ".join(self._stack + [identity])
            raise DefinitionError(source, "", f"references itself through {chain}")
        try:
            document = yaml.load(text, Loader=_YamlLoader)  # noqa: S506 (a SafeLoader)
        except DuplicateKey as duplicate:
            raise DefinitionError(source, "", str(duplicate)) from None
        except yaml.YAMLError as error:
            raise DefinitionError(source, "", f"not valid YAML{_yaml_problem(error, text)}") from None
        except (ValueError, TypeError, OverflowError) as error:     # a scalar the YAML constructors cannot take
            raise DefinitionError(source, "", f"not valid YAML: {' '.join(str(error).split())}") from None
        except RecursionError:
            reason = f"is nested too deeply (more than {MAX_DEPTH} levels) to be a definition"
            raise DefinitionError(source, "", reason) from None
        depth_problem = _structure_problem(document)
        if depth_problem:
            raise DefinitionError(source, "", depth_problem)
        if document is None:
            raise DefinitionError(source, "", "the file is empty")
        context = LoadContext(source, directory, self._resolve)
        self._stack.append(identity)
        try:
            return self._parse_document(Fields(document, context), kind)
        finally:
            self._stack.pop()

    def _parse_document(self, fields: Fields, expected_kind: str | None):
        kind = fields.text("kind", choices=KINDS)
        if expected_kind and kind != expected_kind:
            raise fields.error("kind", f"expected {_with_article(expected_kind)} definition here, but "
                               f"this defines {_with_article(kind)}")
        name = fields.text("name")
        if not NAME_PATTERN.match(name):
            raise fields.error("name", f"'{name}' must start with a letter and use only letters, digits, "
                               "'_', '-' and '.'")
        info = _read_info(fields, kind, name)
        if self.top_info is None:
            self.top_info = info
        return PARSERS[kind](fields, name)

    def _resolve(self, kind: str, raw, fields: Fields, key: str):
        """Resolve a reference found at ``fields.key`` (see the module docstring)."""
        if isinstance(raw, str):
            if _looks_like_path(raw):
                base = fields.context.directory or Path.cwd()
                path = Path(raw) if Path(raw).is_absolute() else base / raw
                problem = file_problem(path)
                if problem:
                    problem = problem.replace("no such file", "does not exist")
                    raise fields.error(key, f"the {kind} file '{raw}' {problem}")
                spec = self.load_file(path, raw, None)
                if spec.kind != kind:
                    raise fields.error(key, f"'{raw}' defines {_with_article(spec.kind)}, not {_with_article(kind)}")
                return spec
            if raw not in builtin_data.names(kind):
                raise fields.error(key, f"unknown {kind} '{raw}'{_suggest(raw, kind)}; built-in "
                                   f"{kind}s: {', '.join(builtin_data.names(kind)) or 'none'}")
            try:
                return self.load_builtin(kind, raw)
            except DefinitionError as error:
                where = f"{error.field}: " if error.field else ""
                raise fields.error(key, f"the built-in {kind} '{raw}' is invalid ({where}{error.reason})") from None
        if isinstance(raw, dict):
            inline = Fields(raw, fields.context, fields.field_path(key))
            if inline.has("kind") and inline.text("kind") != kind:
                raise inline.error("kind", f"expected an inline {kind}")
            name = inline.text("name", f"{fields.field_path(key)}")
            if inline.has("name") and not NAME_PATTERN.match(name):
                raise inline.error("name", f"'{name}' must start with a letter and use only letters, "
                                   "digits, '_', '-' and '.'")
            inline.text("description", "")
            return PARSERS[kind](inline, name)
        raise fields.error(key, f"expected the name of a built-in {kind}, a file path, or an inline "
                           f"mapping of {kind} fields; got {raw!r}")


def file_problem(path: Path) -> str:
    """Why ``path`` cannot be read as a definition file ("no such file", "is a directory", ...),
    or "" if it is a readable regular file."""
    try:
        mode = path.stat().st_mode
    except FileNotFoundError:
        return "no such file"
    except NotADirectoryError:
        return "no such file (a part of the path is not a folder)"
    except OSError as error:
        return f"cannot be read ({error.strerror or error})"
    if stat.S_ISDIR(mode):
        return "is a directory, not a definition file"
    if not stat.S_ISREG(mode):
        return "is not a regular file (a device, pipe or socket), not a definition file"
    return ""


def _exists(path: Path) -> bool:
    try:
        path.stat()
    except (OSError, ValueError):
        return False
    return True


def _yaml_problem(error: yaml.YAMLError, text: str) -> str:
    """One line: where the YAML error is and what it is."""
    mark = getattr(error, "problem_mark", None)
    if mark is not None:
        where = f" at line {mark.line + 1}, column {mark.column + 1}"
        problem = getattr(error, "problem", None) or "syntax error"
    elif isinstance(error, yaml.reader.ReaderError):
        before = text[: error.position]
        where = f" at line {before.count(chr(10)) + 1}, column {len(before) - before.rfind(chr(10))}"
        problem = (f"the character #x{error.character:04x} is not allowed (binary data or a NUL byte)"
                   if isinstance(error.character, int) else str(error.reason))
    else:
        where, problem = "", str(error)
    return where + ": " + " ".join(problem.split())


def _structure_problem(document) -> str:
    """Too deep or too large a document ("" if fine); walked without recursion, so that shared
    aliases count at every use."""
    stack, nodes = [(document, 1)], 0
    while stack:
        node, depth = stack.pop()
        nodes += 1
        if depth > MAX_DEPTH:
            return f"mappings and lists are nested more than {MAX_DEPTH} deep; not a definition"
        if nodes > MAX_NODES:
            return f"holds more than {MAX_NODES} values (aliases counted at each use); not a definition"
        if isinstance(node, dict):
            stack.extend((value, depth + 1) for value in node.values())
        elif isinstance(node, list):
            stack.extend((value, depth + 1) for value in node)
    return ""


def _read_info(fields: Fields, kind: str, name: str) -> DefinitionInfo:
    description = fields.text("description", "")
    sources = fields.raw("sources", [])
    if not isinstance(sources, list) or not all(isinstance(s, str) for s in sources):
        raise fields.error("sources", "expected a list of citations (text)")
    assumptions = fields.raw("assumptions", {})
    if not isinstance(assumptions, dict) or not all(isinstance(v, str) for v in assumptions.values()):
        raise fields.error("assumptions", "expected a mapping {dotted.field.path: reason}")
    for path in assumptions:
        if not _path_exists(fields._data, str(path)):
            raise fields.error("assumptions", f"'{path}' names no field of this file")
    return DefinitionInfo(kind, name, description, tuple(sources), dict(assumptions))


def _path_exists(document, path: str) -> bool:
    node = document
    for part in path.split("."):
        match = re.fullmatch(r"([^\[\]]+)((?:\[\d+\])*)", part)
        if not match or not isinstance(node, dict) or match.group(1) not in node:
            return False
        node = node[match.group(1)]
        for index in re.findall(r"\[(\d+)\]", match.group(2)):
            if not isinstance(node, list) or int(index) >= len(node):
                return False
            node = node[int(index)]
    return True


def _with_article(kind: str) -> str:
    return ("an " if kind[0] in "aeiou" else "a ") + kind.replace("_", " ")


def _looks_like_path(text: str) -> bool:
    return text.endswith((".yaml", ".yml")) or "/" in text or "\\" in text


def _suggest(name: str, kind: str | None) -> str:
    import difflib

    candidates = builtin_data.names(kind) if kind else [n for k in KINDS for n in builtin_data.names(k)]
    close = difflib.get_close_matches(name, candidates, n=1)
    return f" (did you mean '{close[0]}'?)" if close else ""
