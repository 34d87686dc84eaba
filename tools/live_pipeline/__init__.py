"""The live system as separate processes, and the instruments that watch it.

Shared by tools/soak.py, tools/live_accuracy.py and test/reliability:

* :mod:`live_pipeline.processes`: node processes (:class:`NodeRun`), the system of driver, RLS,
  EKF and recorder (:class:`LiveSystem`), per-node parameter overrides;
* :mod:`live_pipeline.monitor`: a monitor node in this process (:class:`Monitor`);
* :mod:`live_pipeline.figures`: sequence gaps, latency percentiles, CPU and RSS of processes;
* :mod:`live_pipeline.length_map`: a length map (25) fitted on a simulated run;
* :mod:`live_pipeline.soak_run`: the soak run, its per-interval figures and its verdict.
"""
