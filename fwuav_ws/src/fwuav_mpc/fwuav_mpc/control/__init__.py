"""The controller core: plain numpy/scipy, no ROS, no studies (docs/model.md §8).

``problem`` (the optimal-control problem: knots, weights, cost, formulations), ``solver`` (the
batched Gauss-Newton solver, ``MpcSolver.solve``), ``schedule`` (which boundary a node answers and
what it predicts there), ``tracking`` (the weighted tracking error against the reference orbit).
"""
