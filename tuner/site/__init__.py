"""The site model, data only (no SUMO): the intersection, its demand profiles and
what arrives (`demand`), a signal's phases and program (`signal`), and a site given
as a SUMO network (`network_site`)."""
