"""The flight model of the flapping-wing UAV: plain numpy/scipy, no ROS.

Modules, one concept each: ``lie`` (SO(3) helpers), ``params`` (the Monarch constants),
``kinematics`` (wing and abdomen motion, Delta schedules), ``aerodynamics`` (quasi-steady blade
elements), ``dynamics`` (Lagrangian mechanics on R^3 x SO(3)^4 and the reduced equations),
``integrator`` (Crouch-Grossman Lie-group Runge-Kutta), ``simulate`` (rollouts).
Every function takes a batch axis first: B trajectories at once, B = 1 for a single one.
"""
