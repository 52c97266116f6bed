"""sd2_bringup: running the SD-2 graph and its experiments.

`launcher` (every node as its own process, a scenario, the run folder),
`scenarios` (what the launcher and the batch runner run), `batch` (the cores
in one loop, no ROS), `monitor` (the summary numbers of both), `stack_params`
(parameter files), `gait_design` (the level gait designed on the model).
"""
