"""The JSBSim coupling: the property contract with a model's parachute system
(:mod:`.contract`), the root and run-script writers (:mod:`.scripts`) and the
drop loop (:mod:`.drop`)."""
