"""The only code that talks to SUMO: its files (`network`, the cache they live in:
`cache`, and a four-leg junction's net and flows: `four_leg_net`), a network's
traffic light read with sumolib (`sumo_net`), any intersection file as the site a run
simulates (`sites`), one run (`loop`, with what it senses at a light: `sensing`, and
what it records: `recording`), the simulations that are not evaluations (`probes`),
the measures, the connected-vehicle queue estimators, the saturation flow, and one
evaluation of a registered controller (`evaluation`, its record: `outcome`)."""
