"""Studies against the paper: the 76 field drops (:mod:`.validation`) and sweeps over the inputs
(:mod:`.sweeps`: altitude, sensitivity, opening methods compared)."""
