"""The trial engine that tuning and calibration share: what a search is (`objective`),
Optuna studies searched by worker processes (`engine`; in reproducible batches,
`batches`), their storages, locks, trials and progress."""
