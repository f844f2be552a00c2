"""Parameters of common materials (docs/materials.md).

Metals: the Mie-Grueneisen EOS with a linear Us-up Hugoniot and elastic-perfectly-plastic
strength (METHOD 11.3). Values: Steinberg, "Equation of state and strength properties of selected
materials", LLNL UCRL-MA-106439 (1996), reference-state columns (rho0, C0, S1, Gamma0, G0, Y0);
the copper test set is the one of METHOD 11.3 used by the elastoplastic impact benchmarks.
Constant G and Y (the pressure, temperature and strain dependence of the Steinberg-Guinan model
is not modelled).

Viscous liquids (METHOD 11.6): a weakly compressible liquid p = rho0 c0^2 (rho/rho0 - 1)
(LinearElastic without strength, no background pressure, METHOD 6.4) with its density, sound
speed and constant dynamic viscosity near room temperature; the sources are in each docstring.
For a viscous test at a lower sound speed use dataclasses.replace(water(), c0=...).
"""

from .materials import LinearElastic, MieGruneisen

__all__ = ["copper_test_set", "copper_ofhc", "aluminium_6061", "steel_4340", "water", "glycerol", "silicone_oil"]


def _metal(function, name, source, rho0, c0, s, gamma0, shear_modulus, yield_stress):
    """A function of no argument returning the named MieGruneisen solid of these parameters; its
    docstring states them, so that it cannot disagree with them."""
    def make():
        return MieGruneisen(rho0=rho0, c0=c0, s=s, gamma0=gamma0, shear_modulus=shear_modulus,
                            yield_stress=yield_stress, name=name)
    make.__name__ = make.__qualname__ = function
    make.__doc__ = (f"{source}: rho0 {rho0:g} kg/m^3, c0 {c0:g} m/s, s {s:g}, Gamma0 {gamma0:g}, "
                    f"G {shear_modulus / 1e9:g} GPa, Y0 {yield_stress / 1e6:g} MPa.")
    return make


copper_test_set = _metal("copper_test_set", "copper",
                         "Copper of the elastoplastic Riemann benchmarks (METHOD 11.3)",
                         8930.0, 3940.0, 1.49, 2.0, 45e9, 90e6)
copper_ofhc = _metal("copper_ofhc", "copper-ofhc", "OFHC copper, Steinberg (1996)",
                     8930.0, 3940.0, 1.489, 2.02, 47.7e9, 120e6)
aluminium_6061 = _metal("aluminium_6061", "aluminium-6061", "Aluminium 6061-T6, Steinberg (1996)",
                        2703.0, 5240.0, 1.40, 1.97, 27.6e9, 290e6)
steel_4340 = _metal("steel_4340", "steel-4340", "Steel 4340, Steinberg (1996)",
                    7850.0, 4578.0, 1.33, 1.67, 77.0e9, 1.03e9)


def _liquid(function, name, source, rho0, c0, viscosity):
    """A function of no argument returning the named viscous liquid; its docstring states its
    parameters and their source."""
    def make():
        return LinearElastic(rho0=rho0, c0=c0, viscosity=viscosity, name=name)
    make.__name__ = make.__qualname__ = function
    make.__doc__ = f"{source}: rho0 {rho0:g} kg/m^3, c0 {c0:g} m/s, viscosity {viscosity:g} Pa s."
    return make


water = _liquid("water", "water",
                "Water at 20 C: density and viscosity 1.0016 mPa s (ISO/TR 3666:1998, the standard value "
                "for viscometer calibration), sound speed (Del Grosso & Mader 1972, J. Acoust. Soc. Am. 52, 1442)",
                998.2, 1482.3, 1.0016e-3)
glycerol = _liquid("glycerol", "glycerol",
                   "Anhydrous glycerol at 20 C: density and viscosity (Segur & Oberstar 1951, Ind. Eng. Chem. "
                   "43, 2117), sound speed at 25 C (CRC Handbook of Chemistry and Physics, speed of sound in "
                   "liquids)", 1261.0, 1904.0, 1.412)
silicone_oil = _liquid("silicone_oil", "silicone-oil-1000cSt",
                       "Polydimethylsiloxane silicone oil of 1000 cSt at 25 C (Dow Corning 200 Fluid / Xiameter "
                       "PMX-200 data sheet: density 971 kg/m^3, sound velocity 987 m/s), viscosity 1000 cSt x "
                       "density", 971.0, 987.0, 0.971)
