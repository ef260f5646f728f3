"""Scenes from a path, YAML text or a dict, all read by torslip's own reader.

A dict is dumped to YAML text here and parsed by the same C++ reader as a file, so that a scene
given as a dict is checked exactly as the program checks a file, with the same messages. The YAML
resolvers below follow YAML 1.2's core schema, as yaml-cpp does: ``207.0e9`` and ``1e-10`` are
numbers (PyYAML's YAML 1.1 default reads them as text) and ``off`` is a word, not false.
"""

import copy
import os
import re

import yaml

from . import _core
from ._errors import InputError

_FLOAT = re.compile(
    r"^(?:[-+]?(?:[0-9][0-9_]*)?\.?[0-9_]*(?:[eE][-+]?[0-9]+)?|[-+]?\.(?:inf|Inf|INF)|\.(?:nan|NaN|NAN))$"
)
_INT = re.compile(r"^[-+]?[0-9]+$")
_BOOL = re.compile(r"^(?:true|True|TRUE|false|False|FALSE)$")
_NULL = re.compile(r"^(?:~|null|Null|NULL|)$")


def _core_schema(cls):
    """The YAML 1.2 core schema's implicit types on a PyYAML loader or dumper class."""
    cls.yaml_implicit_resolvers = {}
    cls.add_implicit_resolver("tag:yaml.org,2002:bool", _BOOL, list("tTfF"))
    cls.add_implicit_resolver("tag:yaml.org,2002:int", _INT, list("-+0123456789"))
    cls.add_implicit_resolver("tag:yaml.org,2002:float", _FLOAT, list("-+0123456789."))
    cls.add_implicit_resolver("tag:yaml.org,2002:null", _NULL, ["~", "n", "N", ""])
    return cls


@_core_schema
class _Loader(yaml.SafeLoader):
    pass


@_core_schema
class _Dumper(yaml.SafeDumper):
    pass


def _no_digit_float(value):
    # The float resolver above also matches ".", "-" and "e5"-like words without a digit.
    return value if any(c.isdigit() for c in value) or "inf" in value.lower() or "nan" in value.lower() else None


def _construct_float(loader, node):
    text = loader.construct_scalar(node)
    if _no_digit_float(text) is None:
        return text
    return yaml.SafeLoader.construct_yaml_float(loader, node)


_Loader.add_constructor("tag:yaml.org,2002:float", _construct_float)


def _represent_float(dumper, value):
    # repr() round-trips every double; the C++ reader parses it back to the same bits.
    if value != value:
        text = ".nan"
    elif value in (float("inf"), float("-inf")):
        text = ".inf" if value > 0 else "-.inf"
    else:
        text = repr(float(value))
    return dumper.represent_scalar("tag:yaml.org,2002:float", text)


_Dumper.add_representer(float, _represent_float)


def _represent_numpy(dumper, value):
    item = value.item()
    return dumper.represent_data(item)


try:
    import numpy as _np

    _Dumper.add_multi_representer(_np.generic, _represent_numpy)
except ImportError:  # numpy is optional for the scene alone
    pass


def yaml_text(scene_dict):
    """The YAML text of a scene given as a dict (block style, keys in the dict's order)."""
    return yaml.dump(scene_dict, Dumper=_Dumper, sort_keys=False, default_flow_style=False)


def yaml_dict(text):
    """A scene's YAML text as a dict, with the numbers and words the C++ reader sees."""
    return yaml.load(text, Loader=_Loader)


def _looks_like_path(text):
    if "\n" in text:
        return False
    return os.path.exists(text) or text.endswith((".yaml", ".yml")) or ":" not in text


def load_scene(scene, name=None):
    """Reads and checks a scene: a path, a YAML text, a dict of the scene file's structure, or a
    Scene already read (returned as it is). Raises InputError, as the program does, naming file,
    line, column and key; ``name`` stands for the file in the messages of a text or a dict."""
    if isinstance(scene, _core.Scene):
        return scene
    if isinstance(scene, dict):
        try:
            return _core.parse_scene(yaml_text(scene), name or "<dict>", os.getcwd())
        except InputError as e:
            raise with_text_number_hint(e, scene) from None
    if isinstance(scene, os.PathLike):
        return _core.load_scene(os.fspath(scene))
    if isinstance(scene, str):
        if _looks_like_path(scene):
            return _core.load_scene(scene)
        return _core.parse_scene(scene, name or "<text>", os.getcwd())
    raise TypeError(f"a scene is a path, a YAML text or a dict, not {type(scene).__name__}")


def scene_dict(scene):
    """The scene as a dict (a deep copy where a dict was given)."""
    if isinstance(scene, dict):
        return copy.deepcopy(scene)
    return yaml_dict(load_scene(scene).text)


_TOKEN = re.compile(r"([^.\[\]]+)|\[(\d+)\]")


def split_key(key):
    """``history.segments[0].cycle.amplitude`` -> ['history', 'segments', 0, 'cycle', 'amplitude']."""
    parts, pos = [], 0
    for m in _TOKEN.finditer(key):
        gap = key[pos : m.start()]
        if gap not in ("", "."):
            raise KeyError(f"{key!r}: not a dotted key (a.b[0].c)")
        parts.append(int(m.group(2)) if m.group(2) is not None else m.group(1))
        pos = m.end()
    if not parts or pos != len(key):
        raise KeyError(f"{key!r}: not a dotted key (a.b[0].c)")
    return parts


def set_key(scene, key, value):
    """Sets ``key`` (dotted, with list indices) in the scene dict; the maps on the way must exist
    except the last one, the lists must hold the index."""
    parts = split_key(key)
    node = scene
    for depth, part in enumerate(parts[:-1]):
        node = _child(node, part, key, parts[: depth + 1], create=depth == len(parts) - 2)
    last = parts[-1]
    if isinstance(last, int):
        if not isinstance(node, list) or last >= len(node):
            raise KeyError(f"{key!r}: no element [{last}] in the scene")
    elif not isinstance(node, dict):
        raise KeyError(f"{key!r}: {_dotted(parts[:-1])} is not a map in the scene")
    node[last] = value


def _child(node, part, key, path, create):
    if isinstance(part, int):
        if isinstance(node, list) and part < len(node):
            return node[part]
        raise KeyError(f"{key!r}: no element {_dotted(path)} in the scene")
    if not isinstance(node, dict):
        raise KeyError(f"{key!r}: {_dotted(path[:-1])} is not a map in the scene")
    if part not in node:
        if not create:
            raise KeyError(f"{key!r}: no key {_dotted(path)} in the scene")
        node[part] = {}
    return node[part]


def _dotted(parts):
    out = ""
    for p in parts:
        out += f"[{p}]" if isinstance(p, int) else ("." if out else "") + p
    return out or "the scene"


def key_marks(text):
    """Each dotted key of a scene's YAML text (``contact.hertz.P``, ``bodies[1].nu``) -> the line
    and column (1-based) of its value, as the reader's messages place them."""
    marks = {}

    def walk(node, path):
        if isinstance(node, yaml.MappingNode):
            for k, v in node.value:
                name = f"{path}.{k.value}" if path else k.value
                marks[name] = (v.start_mark.line + 1, v.start_mark.column + 1)
                walk(v, name)
        elif isinstance(node, yaml.SequenceNode):
            for i, v in enumerate(node.value):
                marks[f"{path}[{i}]"] = (v.start_mark.line + 1, v.start_mark.column + 1)
                walk(v, f"{path}[{i}]")

    try:
        walk(yaml.compose(text, Loader=_Loader), "")
    except yaml.YAMLError:
        return {}
    return marks


def _value_at(scene, key):
    """The value at a dotted key of a scene dict, or None."""
    node = scene
    try:
        for part in split_key(key):
            node = node[part]
    except (KeyError, IndexError, TypeError):
        return None
    return node


TEXT_NUMBER_HINT = (
    "{value!r} is text in the dict, not a number: PyYAML's yaml.safe_load reads YAML 1.1, where a "
    "number such as 210.0e9 or 1e-10 needs a dot and a sign after the e (210.0e+9) and is text "
    "otherwise; give torslip the file itself, torslip.load_scene(path) or torslip.run(path), which "
    "read it as the program does (YAML 1.2), or write such numbers as 210.0e+9"
)


def with_text_number_hint(error, scene):
    """The reader's error on a dict scene, with a word on PyYAML where the value it refuses is a
    number that PyYAML read as text."""
    value = _value_at(scene, error.key) if error.key else None
    if not (isinstance(value, str) and _FLOAT.match(value) and _no_digit_float(value) is not None):
        return error
    message = f"{error.message} ({TEXT_NUMBER_HINT.format(value=value)})"
    return InputError(message, error.file, error.line, error.column, error.key)
