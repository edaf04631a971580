"""The stages of an experiment: tuning, the robustness stage (its results database
and Dask executor), calibration, the estimator experiment, and the statistics they
and the report share."""
