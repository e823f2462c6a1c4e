"""``ModelConfig``: the whole network's sizes, with ``paper()`` / ``cpu()`` presets and plain-data I/O.

``config_to_dict`` turns any of the model's config dataclasses into JSON-able data (dicts, lists, numbers,
strings) for a checkpoint; ``config_from_dict`` rebuilds it strictly: a missing or unknown key raises
:class:`~machagrasp.errors.ConfigError`, so an old checkpoint never silently picks up new defaults.
"""

from __future__ import annotations

import dataclasses
import types
import typing
from dataclasses import dataclass, field
from typing import Any, ClassVar, TypeVar

from ..errors import ConfigError
from ._amplitude import AmplitudeConfig
from ._morphology import MorphologyConfig
from ._pointnet2 import PointNet2Config
from ._score import ScoreConfig


@dataclass(frozen=True)
class ModelConfig:
    """Sizes of :class:`MachaGraspNet`. Defaults are the ``paper`` preset."""

    pointnet: PointNet2Config = field(default_factory=PointNet2Config)
    """Object encoder (f_obj size = ``pointnet.out_dim``)."""
    morphology: MorphologyConfig = field(default_factory=MorphologyConfig)
    """Morphology encoder (also fixes K and D_max)."""
    amplitude: AmplitudeConfig = field(default_factory=AmplitudeConfig)
    """Amplitude predictor."""
    score: ScoreConfig | None = None
    """The success score of candidate articulations (None: a network without one)."""

    NEW_FIELDS: ClassVar[tuple[str, ...]] = ("score",)
    """Fields a checkpoint may lack (made before they existed); their defaults are the model it was."""

    @classmethod
    def paper(cls) -> ModelConfig:
        """The authors' sizes (f_obj 1024, d 128 × 8 layers, m 512, amplitude transformer 8 layers)."""
        return cls(PointNet2Config.paper(), MorphologyConfig.paper(), AmplitudeConfig.paper())

    @classmethod
    def cpu(cls) -> ModelConfig:
        """Scaled for 2 CPU cores: PointNet++ widths ÷2 (f_obj 512), d 64 × 3 layers, m 128."""
        return cls(PointNet2Config.cpu(), MorphologyConfig.cpu(), AmplitudeConfig.cpu())


def config_to_dict(cfg: Any) -> dict[str, Any]:
    """A config dataclass → nested dicts of JSON-able values (tuples become lists)."""
    if not dataclasses.is_dataclass(cfg) or isinstance(cfg, type):
        raise ConfigError(f"config_to_dict expects a config dataclass instance, got {type(cfg).__name__}")

    def convert(v: Any) -> Any:
        if dataclasses.is_dataclass(v) and not isinstance(v, type):
            return {f.name: convert(getattr(v, f.name)) for f in dataclasses.fields(v)}
        if isinstance(v, tuple | list):
            return [convert(x) for x in v]
        return v

    out: dict[str, Any] = convert(cfg)
    return out


C = TypeVar("C")


def _build(tp: Any, value: Any, where: str) -> Any:
    origin = typing.get_origin(tp)
    if dataclasses.is_dataclass(tp) and isinstance(tp, type):
        return _from_dict(tp, value, where)
    if origin is tuple:
        if not isinstance(value, list | tuple):
            raise ConfigError(f"{where} must be a list, got {value!r}")
        (item,) = {a for a in typing.get_args(tp) if a is not Ellipsis}
        return tuple(_build(item, v, f"{where}[{i}]") for i, v in enumerate(value))
    if origin is typing.Literal:
        if value not in typing.get_args(tp):
            raise ConfigError(f"{where} must be one of {typing.get_args(tp)}, got {value!r}")
        return value
    if origin in (typing.Union, types.UnionType):
        inner = [a for a in typing.get_args(tp) if dataclasses.is_dataclass(a) and isinstance(a, type)]
        if value is not None and inner:  # an optional config dataclass
            return _from_dict(inner[0], value, where)
        return value
    if tp is float:
        if isinstance(value, bool) or not isinstance(value, int | float):
            raise ConfigError(f"{where} must be a number, got {value!r}")
        return float(value)
    if tp in (int, bool, str) and type(value) is not tp:
        raise ConfigError(f"{where} must be {tp.__name__}, got {value!r}")
    return value


def _from_dict(cls: type[C], data: Any, where: str) -> C:
    if not isinstance(data, dict):
        raise ConfigError(f"{where} must be a mapping for {cls.__name__}, got {type(data).__name__}")
    assert dataclasses.is_dataclass(cls)
    hints = typing.get_type_hints(cls)
    names = {f.name for f in dataclasses.fields(cls)}
    unknown, missing = set(data) - names, names - set(data)
    missing -= set(
        getattr(cls, "NEW_FIELDS", ())
    )  # a checkpoint may lack these; their defaults are the model it was
    if unknown or missing:
        raise ConfigError(
            f"{where} does not match {cls.__name__}: "
            f"unknown keys {sorted(unknown)}, missing keys {sorted(missing)}",
            fix="the checkpoint was written by another version of the model; retrain or convert it",
        )
    kwargs = {n: _build(hints[n], data[n], f"{where}.{n}") for n in names if n in data}
    return cls(**kwargs)


def config_from_dict(data: dict[str, Any], cls: type[C] = ModelConfig) -> C:  # type: ignore[assignment]
    """Rebuild a config dataclass (``ModelConfig`` unless ``cls`` is given) from :func:`config_to_dict`."""
    return _from_dict(cls, data, cls.__name__)
