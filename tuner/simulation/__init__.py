"""The only code that talks to SUMO: its files (`network`), a network's traffic
light read with sumolib (`sumo_net`), one run (`loop`), the measures, the
connected-vehicle queue estimators, the saturation flow and one evaluation of a
registered controller."""
