"""The configuration's types: strings from ``--config`` read as YAML, then the JSON schema.

``workflow/schemas/config.schema.yaml`` states every key with its type and bounds;
:func:`coerce` first restores the types Snakemake loses on nested ``--config`` values, and
:func:`validate` reports the first violation as one line naming the key (Snakemake's own
``validate`` prints the schema fragment over several lines). What the schema cannot say is
checked next by :mod:`cyclimb.app.config_check`.
"""

from __future__ import annotations

from collections.abc import Mapping


class ConfigError(ValueError):
    """A configuration value the pipeline cannot use; the message is one line."""


def _resolve(node: Mapping, root: Mapping) -> Mapping:
    while "$ref" in node:
        ref = node["$ref"]
        if not ref.startswith("#/"):
            raise ValueError(f"only local $ref is supported, not {ref!r}")
        node = root
        for part in ref[2:].split("/"):
            node = node[part]
    return node


def _types(node: Mapping) -> set:
    t = node.get("type", ())
    return {t} if isinstance(t, str) else set(t)


def coerce(value, schema: Mapping, *, _root: Mapping | None = None):
    """Copy of ``value`` with strings read as YAML where ``schema`` wants a scalar.

    Snakemake's ``--config key=value`` parses a nested mapping with YAML's base loader, so
    ``--config 'uncertainty={"monte_carlo": {"n_samples": 100000}}'`` gives the string
    ``"100000"``. Strings stay strings where the schema allows a string.
    """
    import yaml

    root = schema if _root is None else _root
    node = _resolve(schema, root)
    types = _types(node)
    if isinstance(value, str) and "string" not in types and types & {"number", "integer",
                                                                     "boolean", "null"}:
        try:
            parsed = yaml.safe_load(value) if value.strip() else None
        except yaml.YAMLError:
            return value  # left for the schema to reject, naming the key
        return parsed if not isinstance(parsed, (list, dict)) else value
    if isinstance(value, Mapping):
        props = node.get("properties", {})
        extra = node.get("additionalProperties")
        out = {}
        for k, v in value.items():
            sub = props.get(k, extra if isinstance(extra, Mapping) else None)
            out[k] = coerce(v, sub, _root=root) if sub is not None else v
        return out
    if isinstance(value, list) and isinstance(node.get("items"), Mapping):
        return [coerce(v, node["items"], _root=root) for v in value]
    return value


def fail(key: str, value, why: str):
    """Raise :class:`ConfigError`: ``config <key>=<value>: <why>``, one line."""
    raise ConfigError(f"config {key}={show(value)}: {why}")


def show(value) -> str:
    """A config value as the YAML a user wrote (``75``, ``[72, 75]``, ``{start: 5}``)."""
    if isinstance(value, float):
        return f"{value:g}"
    if isinstance(value, Mapping):
        return "{" + ", ".join(f"{k}: {show(v)}" for k, v in value.items()) + "}"
    if isinstance(value, (list, tuple)):
        return "[" + ", ".join(show(v) for v in value) + "]"
    return repr(value) if isinstance(value, str) else str(value)


def validate(config: Mapping, schema: Mapping) -> None:
    """JSON-schema validation; the first error (in key order) raises one line naming the key."""
    from cyclimb.io import json_schema  # loads jsonschema and pandas: only when validating

    validator = json_schema.draft202012(schema)
    errors = sorted(validator.iter_errors(config), key=lambda e: [str(p) for p in e.path])
    if errors:
        err = errors[0]
        key = "".join(f"[{p}]" if isinstance(p, int) else f".{p}" for p in err.path).lstrip(".")
        message = " ".join(err.message.split())
        if err.validator == "additionalProperties" and isinstance(err.instance, Mapping):
            allowed = sorted(err.schema.get("properties", {}))
            unknown = sorted(set(err.instance) - set(allowed))
            message = (f"unknown key(s) {', '.join(map(repr, unknown))}; allowed: "
                       f"{', '.join(allowed)}")
        if isinstance(err.instance, Mapping) or not key:
            raise ConfigError(f"config {key or '(top level)'}: {message}")
        fail(key, err.instance, message)
