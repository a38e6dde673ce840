"""A design file (design/README.md, schema aerowrench-design/1) as Python values, SI units, body
frame at the centre of mass with z up."""

import json
from dataclasses import dataclass
from pathlib import Path

import numpy as np


@dataclass(frozen=True)
class Rotor:
    position_m: np.ndarray  # r_i in the body frame
    direction: np.ndarray  # v_i, unit (a printed non-unit vector is normalised, as the FMUs do)
    spin: int  # sigma_i: -1 when the propeller's angular velocity points along v_i, else +1
    drag_ratio_m: float  # k_i = c_d / c_f
    thrust_min_N: float
    thrust_max_N: float
    thrust_coefficient: float  # c_f in T = c_f omega^2, omega in rad/s: N s^2/rad^2


@dataclass(frozen=True)
class Design:
    name: str
    mass_kg: float
    gravity_m_s2: float
    inertia_kg_m2: np.ndarray  # 3x3, about the centre of mass in the body frame
    rotors: list  # of Rotor
    raw: dict  # the whole file as read (hover_thrust, provenance, analysis, unknown keys)


def _value(data, key, where, path):
    if key not in data:
        raise ValueError(f"{path}: {where}{key}: missing")
    return data[key]


def _rotor(data, i, path):
    where = f"rotors[{i}]."
    get = lambda key: _value(data, key, where, path)
    direction = np.asarray(get("direction"), dtype=float)
    return Rotor(
        position_m=np.asarray(get("position"), dtype=float),
        direction=direction / np.linalg.norm(direction),
        spin=int(get("spin")),
        drag_ratio_m=float(get("drag_ratio")),
        thrust_min_N=float(get("thrust_min")),
        thrust_max_N=float(get("thrust_max")),
        thrust_coefficient=float(get("thrust_coefficient")),
    )


def read_design(path):
    """The design file `path` as a Design. A missing key is a ValueError naming the file and the
    key (e.g. `d.json: rotors[3].spin: missing`); the C++ reader (aerowrench-design, the FMUs)
    validates the values."""
    data = json.loads(Path(path).read_text())
    rotors = _value(data, "rotors", "", path)
    return Design(
        name=data.get("name", ""),
        mass_kg=float(_value(data, "mass", "", path)),
        gravity_m_s2=float(_value(data, "gravity", "", path)),
        inertia_kg_m2=np.asarray(_value(data, "inertia", "", path), dtype=float),
        rotors=[_rotor(r, i, path) for i, r in enumerate(rotors)],
        raw=data,
    )
