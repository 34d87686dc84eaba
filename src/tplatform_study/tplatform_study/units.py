"""Units and drift cases: which plant parameters change, by how much, drawn how.

A unit is the nominal plant with a manufacturing spread: each parameter of a spread group
is scaled by ``1 + s z`` with ``z`` standard normal clipped to +-3 (``s``: the group's
relative standard deviation), each actuator on its own, so units are asymmetric as built
ones are (paper, Section V-B). A Yeoh row is scaled as a whole (the spread of a membrane's
stiffness, not of the shape of its law).

A drift case changes one group of the unit's parameters between calibration and use by
``1 +- level``, the sign drawn per parameter. The groups split the model where the paper's
argument splits it (Section V-D): *kinematic*, every parameter of l_DE(q), eqs. (2)-(3)
(a_j, b_j, v_j, w_j, b_top, l_cr,j; the calibration identifies b_top and l_cr,j with the
dynamics in step 3 only because the camera cannot see them); *dynamic*, the parameters that
enter the dynamics (8)-(12) but not (3) (C_hj, eta_j, d_x, d_y, d_alpha); two physical
subsets, *elastic* (C_hj: softening, temperature), and *dielectric* (epsilon_r,j:
temperature; it moves the capacitance at a given length, so it acts on the sensing, through
the length map (25), not on the mechanics).

A *warming* case changes no parameter: the DEAs warm up during each use run by the case's
rise (the plant's temperature effect, ``plant_effects`` of the plant file), so epsilon_r,j
and C_hj drift within the run by the plant's temperature coefficients, as the paper's
future-work temperature dependence would, where the calibration run stayed at the plant
file's own (small) rise.

Every draw comes from ``numpy.random.default_rng((seed, unit, stream))``: a unit's numbers
do not depend on how many units a study has, in which order they run or on which worker.
"""
from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass
from typing import Any

import numpy as np

from tplatform_core.params import load_yaml_text
from tplatform_study.spec import WARMING

#: Per-actuator keys of the plant file scaled by each spread setting.
SPREAD_GROUPS: dict[str, tuple[str, ...]] = {
    'spread_geometry': ('a', 'b', 'v', 'w'),
    'spread_C': ('C',),
    'spread_eta': ('eta',),
    'spread_l_cr': ('l_cr',),
}
#: Plant keys changed by each drift kind (pairs, Yeoh rows and scalars alike).
DRIFT_GROUPS: dict[str, tuple[str, ...]] = {
    'kinematic': ('a', 'b', 'v', 'w', 'b_top', 'l_cr'),
    'dynamic': ('C', 'eta', 'd_x', 'd_y', 'd_alpha'),
    'elastic': ('C',),
    'dielectric': ('epsilon_r',),
}
_CLIP = 3.0
_SPREAD_STREAM = 0
_DRIFT_STREAM = 1


def _rng(seed: int, unit: int, stream: int, extra: int = 0) -> np.random.Generator:
    return np.random.default_rng((int(seed), int(unit), int(stream), int(extra)))


def _slots(plant: Mapping[str, Any], key: str) -> list[str]:
    """Names of the independently scaled entries of ``key``: 'a_1', 'a_2'; 'C_1', 'C_2'
    (rows); 'b_top' (scalar)."""
    value = plant[key]
    if isinstance(value, list):
        return [f'{key}_{j + 1}' for j in range(len(value))]
    return [key]


def scale_plant(plant: Mapping[str, Any], factors: Mapping[str, float]) -> dict[str, Any]:
    """A copy of the plant mapping with the entries named in ``factors`` ('a_1', 'C_2',
    'b_top') multiplied by their factor; every other key, known or not, is kept as is."""
    out = {k: (list(v) if isinstance(v, list) else v) for k, v in plant.items()}
    for slot, factor in factors.items():
        if slot in out and not isinstance(out[slot], list):
            out[slot] = float(out[slot]) * factor
            continue
        key, _, j = slot.rpartition('_')
        value = list(out[key])
        row = value[int(j) - 1]
        value[int(j) - 1] = ([float(c) * factor for c in row] if isinstance(row, list)
                             else float(row) * factor)
        out[key] = value
    return out


@dataclass(frozen=True)
class UnitDraw:
    """One unit: its index, its factors on the nominal plant, its plant mapping."""

    index: int
    factors: dict[str, float]
    plant: dict[str, Any]


def draw_unit(nominal: Mapping[str, Any], study: Mapping[str, Any], index: int) -> UnitDraw:
    """Unit ``index`` of the study (values of STUDY_PARAMS): the spread drawn from its own
    stream; the same unit for the same (seed, index), wherever it is drawn."""
    rng = _rng(study['seed'], index, _SPREAD_STREAM)
    factors: dict[str, float] = {}
    for setting, keys in SPREAD_GROUPS.items():
        sigma = float(study[setting])
        for key in keys:
            for slot in _slots(nominal, key):
                z = float(np.clip(rng.standard_normal(), -_CLIP, _CLIP))
                if sigma > 0.0:
                    factors[slot] = 1.0 + sigma * z
    return UnitDraw(index=index, factors=factors, plant=scale_plant(nominal, factors))


def drift_factors(plant: Mapping[str, Any], study: Mapping[str, Any], index: int,
                  kind: str, level: float, case: int) -> dict[str, float]:
    """The factors ``1 +- level`` of drift case number ``case`` (kind, level) of unit
    ``index``; the signs are drawn from the unit's drift stream of that case."""
    if kind not in DRIFT_GROUPS or level == 0.0:    # the unchanged case, a warming
        return {}
    rng = _rng(study['seed'], index, _DRIFT_STREAM, case)
    factors = {}
    for key in DRIFT_GROUPS[kind]:
        for slot in _slots(plant, key):
            sign = 1.0 if rng.random() < 0.5 else -1.0
            factors[slot] = 1.0 + sign * float(level)
    return factors


def case_plant(plant: Mapping[str, Any], study: Mapping[str, Any], kind: str, level: float,
               factors: Mapping[str, float]) -> dict[str, Any]:
    """The plant mapping of a drift case: ``plant`` scaled by ``factors``
    (:func:`drift_factors`), and for a warming of ``level`` [K] its temperature effect set
    to that rise with the study's time constant (the effect switched on; a plant without a
    ``plant_effects`` section, the ideal one, keeps every other effect off)."""
    out = scale_plant(plant, factors)
    if kind == WARMING and level > 0.0:
        section = out.get('plant_effects')
        if section is None:
            from tplatform_hw_sim.effects import PLANT_EFFECT_PARAMS  # noqa: PLC0415
            section = {k: False for k in PLANT_EFFECT_PARAMS.defaults() if k.endswith('_enabled')}
        effects = dict(section)
        effects.update(temperature_enabled=True, temperature_rise=float(level),
                       temperature_time_constant=float(study['warming_time_constant']))
        out['plant_effects'] = effects
    return out


def read_plant_mapping(text: str) -> dict[str, Any]:
    """The plant file's mapping (YAML 1.2 numbers, as the platform loader reads them)."""
    doc = load_yaml_text(text)
    if not isinstance(doc, dict):
        raise ValueError('a plant file must be a YAML mapping')
    return doc
