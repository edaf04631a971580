"""The report's figures, drawn with matplotlib's Agg canvas (no display needed).

Plotting only: every function takes data already computed by tuner.report
(plain DataFrames and dicts) and writes one PNG. No averaging, no statistics.
Figures are built on `matplotlib.figure.Figure` rather than pyplot, so nothing
global changes and no GUI backend is ever touched. One module per family of
figures (paper, tuning, cv, ranking), sharing style's colours, labels and saving.
"""
