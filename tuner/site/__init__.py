"""The site model, data only (no SUMO): the intersection, its demand profiles and
what arrives (`demand`)."""
