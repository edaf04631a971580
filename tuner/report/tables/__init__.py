"""The report's tables: pure functions from the gathered inputs to DataFrames.

tuner.stages.statistics computes every comparison; these functions select, pair with
the paper's values (tuner.report.paper_values) and lay out. Rows are sorted so that the
same inputs in any order give the same table.

One module per family of tables: `tuning` (Table 4, the tuned optimum against the
paper's, the timing sheet, the studies' state), `comparison` (QL-B against typical
control: Tables 5, 6 and 8, the max-outs, the engineer's comparison) and `cv` (Table 3,
the estimators' errors, the penetration sweep).
"""
