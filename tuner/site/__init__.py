"""The site model, data only (no SUMO): the intersection, its demand profiles and
what arrives (`demand`), a signal's phases and program (`signal`), a site given
as a SUMO network (`network_site`) and a four-leg junction described in TOML
(`four_leg`, with its `movements` and turning-movement `counts`)."""
