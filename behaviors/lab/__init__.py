"""Many episodes and trials: batches (process pool or Ray), calibration, experiments,
Table III, reports and benchmarks."""
