"""Parameters of common metals for the Mie-Grueneisen EOS with a linear Us-up Hugoniot and
elastic-perfectly-plastic strength (METHOD 11.3). Values: Steinberg, "Equation of state and
strength properties of selected materials", LLNL UCRL-MA-106439 (1996), reference-state columns
(rho0, C0, S1, Gamma0, G0, Y0); the copper test set is the one of METHOD 11.3 used by the
elastoplastic impact benchmarks. Constant G and Y (the pressure, temperature and strain
dependence of the Steinberg-Guinan model is not modelled). See docs/materials.md.
"""

from .materials import MieGruneisen

__all__ = ["copper_test_set", "copper_ofhc", "aluminium_6061", "steel_4340"]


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
