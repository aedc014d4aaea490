"""Which config keys the selected components read: a key that the user set in a block and
that no selected component reads is an error naming the key, the component selected and the
keys it reads.

A component *reads*, from the blocks of the config:

- the key that selects it (e.g. ``field.model``) and its ``params`` block, when it has one;
- each shared key offered to its kind (``assemble.COMMON_KEYS``, e.g. ``field.c_m``) that its
  ``Params`` declares as a field of the same name, unless its validated params list that
  field in :meth:`~ehdframe.interfaces.Params.unused_fields` (e.g. a flow capillary number
  without an imposed flow).

Keys read by the core rather than by a plugin are listed in :data:`CORE_KEYS`.  A new kind of
component gets the check by its entry in ``assemble.SLOTS`` and ``assemble.COMMON_KEYS``;
:func:`unused_keys` can also be called directly with the readers of one block.  Only keys the
user set count (the raw mapping), never defaults.
"""

from __future__ import annotations

from collections.abc import Iterable, Mapping, Sequence
from dataclasses import dataclass, field
from typing import Any

from ehdframe.interfaces import Params, Plugin

#: blocks whose keys are checked against the selected components
CHECKED_BLOCKS = ("field", "membrane", "bending", "flow", "geometry", "numerics")
#: block -> keys read by the core whatever the selected plugins (the discretisation knobs)
CORE_KEYS: dict[str, tuple[str, ...]] = {
    "geometry": ("initial", "aspect", "reference", "reduced_volume"),
    "numerics": ("preset", "preset_applied", "jacobian", "jacobian_refresh",
                 "jacobian_shape_electric",
                 "jacobian_shape_flow", "jacobian_resolve_max_n", "jacobian_mirror"),
    "field": ("waveform",),  # its kind and params are checked by the waveform slot
}


@dataclass
class Reader:
    """A selected component and where it reads the config."""

    klass: type[Plugin]
    #: e.g. "electrostatics model"
    label: str
    #: dotted path of the key that selected it (``field.model``), or None
    selector: str | None = None
    #: dotted path of its params block (``field.params``), or None
    params_path: str | None = None
    #: dotted paths of the shared keys offered to its kind
    offered: tuple[str, ...] = ()
    #: its validated params (None when they did not validate)
    params: Params | None = None
    #: shared keys it declares but its params make irrelevant -> why
    ignored: dict[str, str] = field(default_factory=dict)

    def __post_init__(self):
        if self.params is not None and not self.ignored:
            self.ignored = dict(self.params.unused_fields())

    def reads(self, block: str) -> set[str]:
        """The keys of ``block`` this component reads."""
        keys = set()
        for path in (self.selector, self.params_path):
            if path and "." in path and path.split(".")[0] == block:
                keys.add(path.split(".", 1)[1])
        fields = self.klass.Params.model_fields
        for path in self.offered:
            head, _, key = path.partition(".")
            if head == block and key in fields and key not in self.ignored:
                keys.add(key)
        return keys

    def describe(self) -> str:
        if self.selector is None:
            return f"the {self.label} {self.klass.name!r}"
        return f"the selected {self.label} ({self.selector}: {self.klass.name})"


def used_keys(block: str, readers: Sequence[Reader]) -> set[str]:
    """The keys of ``block`` that the core or one of ``readers`` reads."""
    used = set(CORE_KEYS.get(block, ()))
    for reader in readers:
        used |= reader.reads(block)
    return used


def unused_keys(block: str, keys_set: Iterable[str], readers: Sequence[Reader],
                values: Mapping[str, Any], alternatives: Mapping[str, str] | None = None,
                ) -> dict[str, str]:
    """``{key: error line}`` for every key set in ``block`` that neither the core nor any of
    ``readers`` (the selected components) reads.  ``values``: the config, for the printed
    value and the block's keys; ``alternatives``: key -> the other registered choices that
    would read it (e.g. ``"field.model: capacitor, sem"``), printed as a hint."""
    from ehdframe.config.loading import _value_repr  # noqa: PLC0415 - loading imports schema

    used = used_keys(block, readers)
    owners = [r for r in readers if r.selector and r.selector.split(".")[0] == block]
    section = values.get(block) if isinstance(values.get(block), Mapping) else {}
    allowed = ", ".join(k for k in section if k in used) or "(none)"
    out = {}
    for key in sorted(set(keys_set) - used):
        why = [r.ignored[key] for r in readers
               if key in r.ignored and f"{block}.{key}" in r.offered]
        who = " and ".join(r.describe() for r in owners) or "the selected components"
        problem = f"not used: {why[0]}" if why else f"not used by {who}"
        line = f"{block}.{key}: {_value_repr(section.get(key))} — {problem}; allowed keys: {allowed}"
        if alternatives and alternatives.get(key) and not why:
            line += f" ({block}.{key} is read with {alternatives[key]})"
        out[key] = line
    return out
