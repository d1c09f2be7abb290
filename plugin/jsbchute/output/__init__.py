"""Outputs from result values: CSV and JSON (:mod:`.tables`), printed text (:mod:`.text`), figures
(:mod:`.plots`), Markdown reports (:mod:`.reports`) and KML (:mod:`.kml`).

Nothing here imports :mod:`jsbchute.coupling`, :mod:`jsbchute.studies` or :mod:`jsbchute.mission`: results
are passed in, so that the layers above can use these writers.
"""
