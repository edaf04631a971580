"""The report of an experiment on a SUMO-network site (RESCO's cologne1, a four-leg
junction): every controller of the robustness stage on the held-out seeds at the
site's own demand, against the baseline (paired by seed) and against the network's
own program, with what tuning each cost, beside the site's reference figures.

The reference is `reference.toml` beside the site's net file, when there is one
(scenarios/networks/cologne1/reference.toml holds RESCO's recorded delays): delays
recorded elsewhere, perhaps on another simulator, so the report compares ratios to
each one's own program, and says which simulator each comes from.

What the report computes: `held_out` (the robustness stage's results per controller
and per perturbed scenario), `details` (the runs at the site's own demand, per phase
and per approach), `lights` (on a site of several lights, each light's delay and the
net's geometry for its picture), `reference` (the delays recorded elsewhere) and
`programs` (the tuned programs for sumo-gui); how it writes them: `sections`
(report.md's markdown) and `build` (every file of the report).
"""
