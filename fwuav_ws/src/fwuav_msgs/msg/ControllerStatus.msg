# Outcome of one MPC re-optimization (one per flapping period).
# stamp: simulation time of the period boundary the solve started from.
std_msgs/Header header
uint32 period_index
# Wall time of the solve [s].
float64 solve_time_s
# Iterations of the optimizer.
uint32 iterations
# Predicted horizon cost at the returned solution, and at Delta = 0 [-].
float64 cost
float64 cost_at_zero
# True if the optimizer converged within its budget; false if a fallback was published.
bool success
# Human-readable outcome, e.g. "converged", "time budget exceeded: best iterate sent".
string message
