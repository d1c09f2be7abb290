"""Airdrop missions: scenarios (:mod:`.scenario`), the drops and the CARP (:mod:`.carp`), the dispersion of
sampled drops (:mod:`.dispersion`) and their Monte Carlo run on Dask (:mod:`.montecarlo`)."""
