"""Studies of the controller without ROS: the robustness campaign on Dask (its table, summary and
figures), Fig. 4, and the in-process closed-loop bench."""
