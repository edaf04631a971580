"""`tuner report`: the tuned timing, tables and figures of one experiment.

tuner.report.inputs gathers every input once (studies, robustness results,
estimation, sweep, calibration scores, runs for the figures); tables and claims
compute from it; the section modules (paper, engineer, intersection, cv,
figures) write markdown with tuner.report.markdown; build assembles
reports/<name>/ and holds the command line (`build_report`, `add_parser`).
Statistics live in tuner.stages.statistics, drawing in tuner.report.plots, the paper's numbers
in tuner.report.paper_values.

Rebuilding from the same studies and results gives byte-identical CSV files:
rows are sorted and every number has a fixed format.
"""
