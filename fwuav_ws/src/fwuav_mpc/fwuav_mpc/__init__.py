"""fwuav_mpc: model-predictive control of the flapping-wing UAV.

Grouped by role, bottom to top, as fwuav_sim is: ``control`` (the controller core: problem, solver,
answer schedule, tracking error; no ROS, no studies), ``studies`` (campaign, figures, in-process
bench; no ROS), ``ros`` (the MPC node, the demo's processes, the free-running bench), ``verb`` (the
``./fwuav`` commands). A module imports only its own layer or those below.
"""
