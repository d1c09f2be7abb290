"""The physics the opening models stand on: the standard atmosphere (:mod:`.atmosphere`), the canopy's
geometry and air masses (:mod:`.canopy`, eqns 2, 7-9) and the cloth's effective porosity (:mod:`.porosity`)."""
