# Parameters of fwuav_mpc/mpc_node (node name fwuav_mpc; the controller node hosting the MPC): every parameter at its default.
# Installed to share/fwuav_mpc/config/mpc_node.yaml. Copy it, change what you need, and pass it:
#   ros2 run fwuav_mpc mpc_node --ros-args --params-file mpc_node.yaml
#   ./fwuav mpc --params-file fwuav_ws/src/fwuav_mpc/config/mpc_node.yaml
# A -p name:=value (or a ./fwuav option) after the file wins; decimal parameters also take
# whole numbers (20 = 20.0). An unknown name, a wrong type or a value out of range stops the
# node with exit status 2 and a message naming the parameter and what it accepts.
# The MPC's own settings (horizon_periods to seed) apply to controller mpc only, the rt_* ones to rt-mpc only,
# policy to learned only.
fwuav_mpc:
  ros__parameters:
    # the controller: rt-mpc | mpc | learned | open-loop | MODULE:CLASS | path/to/file.py:CLASS (docs/controllers.md) (a string)
    controller: mpc
    # hover-orbit scenario: reference X_d and hover kinematics (a string)
    reference: hover_abdomen
    # aerodynamic variant of the plant (paper | consistent); empty: the reference's (a string)
    variant: ""
    # the simulator's integrator steps per period (the prediction model's) (an integer in [10, 10000])
    substeps_per_period: 100
    # knot intervals per period (an integer in [2, 100])
    n_s: 10
    # what the sixth Delta acts on: psi_0 | psi_m, as the simulator's sixth_control; empty: the MPC formulation's (psi_0 for paper, psi_m for authors) (a string)
    sixth_control: ""
    # whether the plant's joint motion carries dDelta/dt: with | without (the authors' kinematics; fly it with sim_node delta_rates:=without); empty: the reference's; docs/model.md §3.3 (a string)
    delta_rates: ""
    # answer periods 0 .. periods-1, then exit once boundary `periods` arrives (the last command was flown); 0 = every period, until stopped (an integer in [0, 10000000])
    periods: 0
    # answer one period ahead, from the next boundary state predicted with the command sent, so that a free-running simulator (sim_node lockstep:=false wait_first_command:=true) has each command before its period starts; docs/model.md §8.3 (true or false)
    ahead: false
    # with ahead: answer this many periods ahead (2: a command has two periods of wall time, so one slow solve is still in time; the demo's free-running choice) (an integer in [1, 4])
    ahead_periods: 1
    # a path file to fly from period 0 (docs/maneuvers.md: hover / to segments, NED metres relative to the start); every orbit it needs must be in the family or the orbit cache (./fwuav demo --path computes them first). Empty: hover the reference; a path can also be given later, service fwuav/set_path (a string)
    path: ""
    # threads of the compiled flight model in this process; 0: numba's default (one per core); 1 leaves the other cores to the simulator and the recorder in a free-running loop (an integer in [0, 256])
    kernel_threads: 0
    # prefix of this vehicle's TF frame names (e.g. uav1/), for the path's frame; auto: the node's namespace (/uav1 -> uav1/, none at the root), as the simulator's; docs/ros2.md, Frames (a string)
    frame_prefix: auto
    # prediction horizon [periods] (an integer in [1, 10])
    horizon_periods: 2
    # MPC problem: paper (sixth control on psi_0, |Delta| <= 0.2) | authors (their code: sixth control on psi_m, Delta changes <= 0.05 rad per interval, |Delta| <= 0.25; fly it with sim_node sixth_control:=psi_m); docs/model.md §8 (a string)
    formulation: paper
    # knot weights W_i of the cost: boundaries (1 at the period boundaries, 3e-4 inside; meets the issue-#11 errors) | paper (10^linspace(-0.5, 1, N_p)); docs/model.md §8.2 (a string)
    weighting: boundaries
    # box bound on every Delta value [rad]; 0: the formulation's (0.2 paper, 0.25 authors) (a number in [0, 1.5])
    delta_bound_rad: 0.0
    # wall-clock safety cap of one solve [s]; flagged in the status when it binds (a number in [0.01, 3600])
    time_budget_s: 600.0
    # work budget: Gauss-Newton iterations per descent (a solve is 1 + extra_starts descents) (an integer in [0, 10000])
    max_iterations: 40
    # work budget: difference Jacobians per descent (an integer in [1, 1000])
    max_jacobians: 2
    # forward-difference step of the Jacobian [rad] (a number in [1e-09, 0.01])
    fd_step_rad: 0.0001
    # work budget: descents besides the warm start (perturbed starts; the lowest J wins) (an integer in [0, 100])
    extra_starts: 2
    # seed of the perturbed starts (with the period index) (an integer in [0, 2147483647])
    seed: 0
    # work budget: Gauss-Newton steps per period at most (a solve flies at most 3 + 3 x this one-period rollouts) (an integer in [0, 100])
    rt_iterations: 3
    # weight of ||Delta||^2 in the one-period cost [1/rad^2] (a number in [1e-06, 100])
    rt_lam: 0.03
    # first Jacobian of a solve: orbit (the map's at the orbit, no rollouts) | difference (forward differences, 12 rollouts more) (a string)
    rt_jacobian: orbit
    # the policy file (.npz, made by ./fwuav train); empty: the shipped policy for the paper's closed loop. A policy trained for another plant is refused, naming the difference (a string)
    policy: ""
