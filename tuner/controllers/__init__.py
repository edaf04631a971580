"""Signal controllers in plain Python, testable without SUMO: what a controller is
(`base`), the paper's two (`actuated`), one module per peer, and the `registry` that
names them for experiment files. Adding a controller is one module here and one
registry entry."""
