"""Experiment files (studies/*.toml): the file and its outputs (`file`, under a
`root`), its studies (`study`) and their search spaces (`space`), and the robustness
stage's settings (`robustness`)."""
