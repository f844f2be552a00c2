"""Materials: the equations of state (and strength) of libcsph, in SI units.

Fluids
    :class:`IdealGas`, :class:`StiffenedGas`: ``p = (gamma - 1) rho e - gamma p_inf``
    (``p_inf = 0`` is the ideal gas), ``c^2 = gamma (p + p_inf) / rho``.
Solids and condensed matter
    :class:`MieGruneisen`: linear ``Us = c0 + s up`` Hugoniot reference curve
    with Grueneisen coefficient ``gamma0``; :class:`LinearElastic`:
    ``p = rho0 c0^2 (rho/rho0 - 1)``, independent of e. Both take an optional
    shear modulus (deviatoric stress) and von Mises yield stress with linear
    hardening.

The pressure is clamped below at ``p_min`` and the sound speed at
``cs_floor``. Every material takes a dynamic ``viscosity`` (Pa s, default 0:
inviscid): a Newtonian viscous stress (METHOD 1.5, 6.1; docs/theory/viscosity.md)
for fluids; a solid (``shear_modulus > 0``) cannot have one yet. Materials are immutable values: two materials with equal
parameters (and name) are the same material of a scene. :class:`Prescribed`
wraps any of them for particles whose motion is prescribed (pistons, clamps,
anvils, moving walls; docs/boundaries.md).
"""

import math
import numbers
from dataclasses import dataclass, fields

from . import _core
from .errors import InputError

__all__ = ["Material", "IdealGas", "StiffenedGas", "MieGruneisen", "LinearElastic", "Prescribed"]


class Material:
    """Common interface of the materials: library parameters and EOS helpers.

    The parameters are checked by the library (``csph_material_check``). The
    helpers evaluate the library's own equation of state with one call per
    array; they accept scalars or arrays (broadcast) and check the states as
    the library checks initial particles.
    """

    eos = "ideal"

    def __post_init__(self):
        owner = type(self).__name__
        for f in fields(self):
            value = getattr(self, f.name)
            if f.name == "name":
                if not isinstance(value, str):
                    raise TypeError(f"{owner}: name must be a str, got {value!r}")
                continue
            if isinstance(value, bool) or not isinstance(value, numbers.Real):
                raise TypeError(f"{owner}: {f.name} must be a number, got {value!r}")
            object.__setattr__(self, f.name, float(value))
        problem = _core.check_material(self.params())
        if problem:
            name, message = problem
            if name is None:
                raise ValueError(f"{owner}: {message}")
            rule = _core.MATERIAL_PARAMS[name]["rule"]
            raise ValueError(f"{owner}: {name} = {getattr(self, name)!r} {rule}")

    def params(self):
        """Parameters as the library takes them: dict with eos and the
        csph_material members this material sets."""
        return {key: getattr(self, key) for key in _core.MATERIAL_PARAMS if hasattr(self, key)}

    @property
    def label(self):
        """The name if given, else the kind and first parameter, e.g. "IdealGas(gamma=1.4)"."""
        if self.name:
            return self.name
        first = fields(self)[0].name
        return f"{type(self).__name__}({first}={getattr(self, first):g})"

    def _eval(self, quantity, rho, x):
        try:
            out = _core.material_eval(self.params(), quantity, rho, x)
        except InputError as err:
            raise InputError(f"{self.label}: {quantity} of state {err.index}: {err}") from None
        return float(out) if out.ndim == 0 else out

    def pressure(self, rho, e):
        """Pressure in Pa from density rho (kg/m^3) and specific internal energy e (J/kg)."""
        return self._eval("pressure", rho, e)

    def energy(self, rho, p):
        """Specific internal energy in J/kg from density rho (kg/m^3) and pressure p (Pa)."""
        return self._eval("energy", rho, p)

    def sound_speed(self, rho, e):
        """Bulk sound speed in m/s from density rho and specific internal energy e.

        An automatic floor (``cs_floor = 0``) is resolved only when a simulation
        starts, so here it is no floor.
        """
        return self._eval("sound_speed", rho, e)


class _Solid(Material):
    @property
    def has_strength(self):
        """True if the material carries deviatoric stress (shear_modulus > 0)."""
        return self.shear_modulus > 0.0


#: The parameters every solid takes after its own, with their defaults.
_SOLID_OPTIONS = {"p_min": -math.inf, "cs_floor": 0.0, "shear_modulus": 0.0,
                  "yield_stress": math.inf, "hardening": 0.0, "viscosity": 0.0, "name": ""}


def _solid(cls):
    """cls as a frozen dataclass of the parameters it declares followed by _SOLID_OPTIONS."""
    annotations = dict(cls.__dict__.get("__annotations__", {}))
    for key, default in _SOLID_OPTIONS.items():
        annotations[key] = type(default)
        setattr(cls, key, default)
    cls.__annotations__ = annotations
    return dataclass(frozen=True)(cls)


@dataclass(frozen=True)
class IdealGas(Material):
    """Ideal gas, p = (gamma - 1) rho e, no negative pressures (p_min = 0).

    Parameters
    ----------
    gamma : float
        Ratio of specific heats, > 1. Default 1.4 (air).
    cs_floor : float
        Lower bound of the sound speed in m/s, >= 0. Default 0 means
        automatic: 1e-3 of the largest initial sound speed of the material.
    viscosity : float
        Dynamic viscosity in Pa s, >= 0. Default 0: inviscid.
    name : str
        Optional label, e.g. "air"; a scene's materials can be referred to by it.
    """

    gamma: float = 1.4
    cs_floor: float = 0.0
    viscosity: float = 0.0
    name: str = ""

    eos = "ideal"
    p_inf = 0.0
    p_min = 0.0


@dataclass(frozen=True)
class StiffenedGas(Material):
    """Stiffened gas, p = (gamma - 1) rho e - gamma p_inf (liquids, e.g. water).

    Parameters
    ----------
    gamma : float
        Exponent, > 1 (water: 4.4).
    p_inf : float
        Stiffening pressure in Pa, >= 0 (water: 6e8).
    p_min : float
        Pressure floor in Pa (cavitation cut-off). Default -inf: no floor;
        the law itself needs p >= -p_inf.
    cs_floor : float
        Lower bound of the sound speed in m/s, >= 0. Default 0 means
        automatic: 1e-3 of the largest initial sound speed of the material.
    viscosity : float
        Dynamic viscosity in Pa s, >= 0 (water 1.0e-3). Default 0: inviscid.
    name : str
        Optional label, e.g. "water"; a scene's materials can be referred to by it.
    """

    gamma: float
    p_inf: float
    p_min: float = -math.inf
    cs_floor: float = 0.0
    viscosity: float = 0.0
    name: str = ""

    eos = "stiffened"


@_solid
class MieGruneisen(_Solid):
    """Mie-Grueneisen EOS on a linear Us-up Hugoniot (metals, condensed matter),
    optionally a solid with elastic-plastic strength.

    Parameters
    ----------
    rho0 : float
        Reference density in kg/m^3, > 0.
    c0 : float
        Bulk sound speed at rho0 (Hugoniot intercept) in m/s, > 0.
    s : float
        Hugoniot slope dUs/dup, >= 0.
    gamma0 : float
        Grueneisen coefficient, > 0.
    p_min : float
        Pressure floor in Pa (spall cut-off). Default -inf: tension allowed.
    cs_floor : float
        Lower bound of the sound speed in m/s, >= 0; 0 (default) = automatic.
    shear_modulus : float
        Shear modulus G in Pa, >= 0. Default 0: a fluid; G > 0 gives
        deviatoric stress.
    yield_stress : float
        von Mises yield stress Y0 in Pa, >= 0. Default inf: purely elastic.
    hardening : float
        Linear hardening modulus in Pa, Y = Y0 + hardening * plastic strain, >= 0.
    viscosity : float
        Dynamic viscosity in Pa s, >= 0, for a fluid (shear_modulus 0). Default 0.
    name : str
        Optional label, e.g. "aluminium".
    """

    rho0: float
    c0: float
    s: float
    gamma0: float

    eos = "mie_gruneisen"


@_solid
class LinearElastic(_Solid):
    """Linear EOS p = rho0 c0^2 (rho/rho0 - 1), independent of the internal
    energy (elastic wave tests); with shear_modulus > 0 a linear elastic
    (or elastic-plastic) solid, with 0 a linear acoustic medium.

    A given pressure does not set the state: the pressure follows from the
    density, and the internal energy is 0 when p is given.

    Parameters
    ----------
    rho0 : float
        Reference density in kg/m^3, > 0.
    c0 : float
        Bulk sound speed in m/s, > 0.
    p_min : float
        Pressure floor in Pa. Default -inf: tension allowed.
    cs_floor : float
        Lower bound of the sound speed in m/s, >= 0; 0 (default) = automatic.
    shear_modulus : float
        Shear modulus G in Pa, >= 0. Default 0.
    yield_stress : float
        von Mises yield stress Y0 in Pa, >= 0. Default inf: purely elastic.
    hardening : float
        Linear hardening modulus in Pa, >= 0.
    viscosity : float
        Dynamic viscosity in Pa s, >= 0, for a fluid (shear_modulus 0). Default 0.
    name : str
        Optional label.
    """

    rho0: float
    c0: float

    eos = "linear"


@dataclass(frozen=True)
class Prescribed(Material):
    """A material whose particles move as prescribed: boundary particles.

    They keep the velocity they are given (the position advances with it;
    velocity, energy, density and stress are not integrated: their own rates
    are discarded) and take part in the pairs like any particle, so their state
    (density, pressure, stress, velocity, through ``material``'s equation of
    state) enters the contact solver: a piston, a clamp, a rigid anvil, a
    moving wall. The work their pairs do on the other particles is
    ``Simulation.stats()["work"]``, which :meth:`Simulation.drift` counts; the
    other sums of the stats leave them out. A piston acts as a rigid one when
    its impedance rho c is large against the body's (a dense material): the
    contact velocity differs from the piston's by about p / (rho c)_piston.

    Parameters
    ----------
    material : Material
        The equation of state (and strength) of the particles.
    name : str
        Optional label; default "prescribed " and the material's label.
    """

    material: Material
    name: str = ""

    def __post_init__(self):
        if not isinstance(self.material, Material) or isinstance(self.material, Prescribed):
            raise TypeError(f"Prescribed: material must be a pycsph material (not a Prescribed one), "
                            f"got {self.material!r:.80}")
        if not isinstance(self.name, str):
            raise TypeError(f"Prescribed: name must be a str, got {self.name!r}")

    @property
    def eos(self):
        """The equation of state of the wrapped material."""
        return self.material.eos

    def params(self):
        """The wrapped material's parameters with ``motion = "prescribed"``."""
        return dict(self.material.params(), motion="prescribed")

    @property
    def label(self):
        """The name if given, else "prescribed " and the material's label."""
        return self.name or f"prescribed {self.material.label}"

    def __getattr__(self, key):
        """The wrapped material's parameters and properties (e.g. shear_modulus)."""
        if key.startswith("_") or key == "material":
            raise AttributeError(key)
        return getattr(self.material, key)
