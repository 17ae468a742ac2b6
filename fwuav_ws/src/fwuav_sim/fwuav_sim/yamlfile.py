"""Strict YAML for the files users write (scenarios, orbits, ROS parameter files): what YAML itself
accepts but nobody meant is refused in one line ``FILE:LINE:COLUMN: what, and what to write``.

PyYAML reads YAML 1.1, where a plain ``yes``/``no``/``on``/``off`` is a boolean (``variant: no``
becomes False), ``010`` is the octal 8, ``1:30`` is the base-60 number 90, a key given twice keeps
the last value silently, and ``1e3`` (without a dot) is a string. Here the duplicate key, the
YAML 1.1 booleans, octals and base-60 numbers are refused; ``1e3`` is read as the number 1000.0
(YAML 1.2); a key must be a plain scalar. No ROS, stdlib and PyYAML only.
"""
from __future__ import annotations

import re
from typing import Any

import yaml


class YamlFileError(ValueError):
    """A YAML file cannot be read as meant; the message is ``FILE:LINE:COLUMN: why``."""


#: Plain scalars that YAML 1.1 reads as booleans, but that a user may have meant as words.
YAML11_BOOLEANS = {"y", "Y", "yes", "Yes", "YES", "n", "N", "no", "No", "NO", "on", "On", "ON", "off", "Off", "OFF"}
OCTAL = re.compile(r"^[-+]?0[0-7_]+$")
SEXAGESIMAL = re.compile(r"^[-+]?[0-9][0-9_]*(:[0-5]?[0-9])+(\.[0-9_]*)?$")
#: YAML 1.2 floats that YAML 1.1 (PyYAML) leaves as strings: an exponent without a dot (1e3, 2E-5).
FLOAT_12 = re.compile(r"^[-+]?(\.[0-9]+|[0-9]+(\.[0-9]*)?)([eE][-+]?[0-9]+)$")


def _where(source: str, mark) -> str:
    return f"{source}:{mark.line + 1}:{mark.column + 1}" if mark is not None else source


class _StrictLoader(yaml.SafeLoader):
    source = "<yaml>"
    scalars = True  #: refuse the YAML 1.1 booleans, octals and base-60 numbers

    def construct_mapping(self, node, deep=False):
        if isinstance(node, yaml.MappingNode):
            self.flatten_mapping(node)
            seen: dict[Any, Any] = {}
            for key_node, _ in node.value:
                here = _where(self.source, key_node.start_mark)
                if not isinstance(key_node, yaml.ScalarNode):
                    raise YamlFileError(f"{here}: a key must be a plain name, got a {key_node.id}")
                key = self.construct_object(key_node, deep=deep)
                if key in seen:
                    raise YamlFileError(f"{here}: key {key!r} given twice (first at line {seen[key].line + 1}); "
                                        "YAML would keep the last one silently")
                seen[key] = key_node.start_mark
        return super().construct_mapping(node, deep=deep)

    def construct_scalar(self, node):
        value = super().construct_scalar(node)
        if self.scalars and isinstance(node, yaml.ScalarNode) and node.style is None and node.tag in (
                "tag:yaml.org,2002:bool", "tag:yaml.org,2002:int", "tag:yaml.org,2002:float"):
            here = _where(self.source, node.start_mark)
            if value in YAML11_BOOLEANS:
                raise YamlFileError(f"{here}: {value!r} is a boolean in YAML 1.1; write true or false, or quote it "
                                    f"('{value}') for the word")
            if OCTAL.match(value) and value.lstrip("+-") not in ("0",):
                raise YamlFileError(f"{here}: {value!r} is an octal number in YAML 1.1 ({int(value.replace('_', ''), 8)}); "
                                    "write it without the leading 0, or quote it")
            if SEXAGESIMAL.match(value):
                raise YamlFileError(f"{here}: {value!r} is a base-60 number in YAML 1.1; write the number, or quote it")
        return value


_StrictLoader.add_implicit_resolver("tag:yaml.org,2002:float", FLOAT_12, list("-+0123456789."))


def load(text: str, source: str, yaml11_scalars: bool = True) -> Any:
    """The document in ``text`` (read from ``source``, named in every message); YamlFileError in one
    line for invalid YAML (where, and PyYAML's problem) and for what YAML accepts but was not meant.
    ``yaml11_scalars=False`` lets the YAML 1.1 booleans, octals and base-60 numbers through (a ROS
    parameters file: rcl reads its values itself, ``yes`` as true, and the node checks each type)."""
    loader = _StrictLoader(text)
    loader.source, loader.scalars = source, yaml11_scalars
    try:
        return loader.get_single_data()
    except yaml.MarkedYAMLError as exc:
        mark = exc.problem_mark or exc.context_mark
        problem = exc.problem or exc.context or "not valid YAML"
        context = f" ({exc.context})" if exc.context and exc.problem else ""
        raise YamlFileError(f"{_where(source, mark)}: not valid YAML: {problem}{context}") from None
    except yaml.YAMLError as exc:
        raise YamlFileError(f"{source}: not valid YAML: {str(exc).splitlines()[0]}") from None
    finally:
        loader.dispose()
