"""Report sections on the simulated intersection, one module each: the simulator
set-up, its calibration (from what `tuner calibrate` stored) with the validation rows
it never fitted, and scenario 1-1 explained. Simulates nothing."""
