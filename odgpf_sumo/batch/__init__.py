"""Batches of runs in surrounding traffic: seeds x functions, paired, on local processes or Dask.

Modules: orchestrate (run_batch), tasks (what a worker runs), pool (local worker
processes), dask_executor, io (runs.csv and its journal), compare
(comparison.csv), stats, figures. Nothing is imported here, so that a worker
process loads only what it needs.
"""

DEFAULT_TASK_TIMEOUT_S = 900.0
"""A warm-up or run that takes longer than this (wall time) is ended and recorded as failed [s]
(``run_scenario.py --task-timeout``)."""
